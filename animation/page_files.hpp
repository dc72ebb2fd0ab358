// What the pages of this folder (animation_page.hpp, explorer_page.hpp) are made of: files
// read whole, scripts and JSON made safe to inline in a <script> element.
#pragma once

#include <filesystem>
#include <string>

namespace whipple::animation {

/// The file at `path`. @throws InputError naming it when it cannot be read.
std::string read_whole_file(const std::filesystem::path& path);

/// A script to inline in a <script> element, which would end at a "</script" inside it.
/// @throws InputError naming the file when it cannot be read or holds "</script".
std::string read_script(const std::filesystem::path& path);

/// JSON inside a <script> element: '<' only occurs in its strings, where \u003c spells it, so
/// that no "</script" or "<!--" of a bicycle's name ends or changes the element.
std::string script_safe_json(const std::string& json);

}  // namespace whipple::animation

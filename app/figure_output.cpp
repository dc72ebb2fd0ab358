#include "figure_output.hpp"

#include <system_error>

#include "whipple/common/atomic_file.hpp"
#include "whipple/common/concat.hpp"

namespace whipple::app {

void create_figure_directory(const std::filesystem::path& directory, std::string_view option) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) throw OutputError(concat({option, ": cannot create ", directory.string(), ": ", error.message()}));
}

std::vector<std::string> draw_figures_into(const std::filesystem::path& directory,
                                           const std::vector<FigureSpec>& figures,
                                           const std::filesystem::path& python) {
  std::vector<std::string> files;
  for (const std::string& file : draw_figures(directory, figures, python)) files.push_back((directory / file).string());
  return files;
}

std::string figures_text(const std::vector<std::string>& files) {
  if (files.empty()) return "";
  std::string out = "figure:";
  for (const std::string& file : files) out += concat({" ", file});
  return out + "\n";
}

}  // namespace whipple::app

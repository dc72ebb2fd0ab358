// A parse callback for nlohmann::json that follows the reader's place in the document:
// nlohmann keeps only the last of repeated keys and names no field when a number overflows
// a double, so the readers of JSON input (parameter files, study descriptions) watch the
// path of keys and array indices to the value being read while parsing.
#pragma once

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "whipple/common/concat.hpp"

namespace whipple {

/// `Json` is nlohmann::json or nlohmann::ordered_json; pass std::ref of a watch to parse().
template <class Json>
class JsonPathWatch {
 public:
  bool operator()(int /*depth*/, typename Json::parse_event_t event, Json& parsed) {
    using Event = typename Json::parse_event_t;
    switch (event) {
      case Event::object_start:
        open_.emplace_back().array = false;
        break;
      case Event::array_start:
        open_.emplace_back().array = true;
        break;
      case Event::object_end:
      case Event::array_end:
        open_.pop_back();
        count_element();
        break;
      case Event::key:
        note_key(parsed.template get<std::string>());
        break;
      case Event::value:
        count_element();
        break;
    }
    return true;
  }

  /// The path of the first key repeated within its object, if any.
  const std::optional<std::string>& repeated() const { return repeated_; }

  /// The path to the value being read: "grid.speed[2]".
  std::string path() const {
    std::string text;
    for (const Container& container : open_) {
      if (container.array) {
        text = concat({text, "[", std::to_string(container.index), "]"});
      } else if (!container.key.empty()) {
        text = text.empty() ? container.key : concat({text, ".", container.key});
      }
    }
    return text;
  }

 private:
  struct Container {
    bool array = false;
    std::size_t index = 0;       ///< arrays: the element being read
    std::string key;             ///< objects: the key being read
    std::set<std::string> keys;  ///< objects: the keys so far
  };
  void note_key(std::string key) {
    Container& object = open_.back();
    object.key = std::move(key);
    if (!object.keys.insert(object.key).second && !repeated_) repeated_ = path();
  }
  void count_element() {
    if (!open_.empty() && open_.back().array) ++open_.back().index;
  }
  std::vector<Container> open_;
  std::optional<std::string> repeated_;
};

}  // namespace whipple

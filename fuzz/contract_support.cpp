// Helpers shared by the contracts (contract.hpp).
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "contract.hpp"

namespace standoff::fuzz {

using json = nlohmann::json;

bool is_one_line(std::string_view message) {
  return !message.empty() && message.find_first_of("\n\r\v\f") == std::string_view::npos;
}

std::string excerpt(std::string_view message) {
  constexpr std::size_t shown = 300;
  std::string text(message.substr(0, shown));
  if (message.size() > shown) text += "...";
  return text;
}

std::string expected_error(const Error& error, std::string_view stage) {
  if (is_one_line(error.what())) return "";
  return std::string(stage) + ": the message is empty or spans lines: \"" + excerpt(error.what()) +
         "\"";
}

void substitute_non_finite(json& root) {
  std::vector<json*> pending{&root};
  while (!pending.empty()) {
    json& node = *pending.back();
    pending.pop_back();
    if (node.is_string()) {
      const std::string& text = node.get_ref<const std::string&>();
      if (text == "__nan__") {
        node = std::nan("");
      } else if (text == "__inf__") {
        node = HUGE_VAL;
      } else if (text == "__-inf__") {
        node = -HUGE_VAL;
      }
    } else if (node.is_structured()) {
      for (json& child : node) pending.push_back(&child);
    }
  }
}

std::string non_finite_path(const json& root, const std::string& root_path) {
  std::vector<std::pair<const json*, std::string>> pending{{&root, root_path}};
  while (!pending.empty()) {
    const auto [node, path] = pending.back();
    pending.pop_back();
    if (node->is_number_float() && !std::isfinite(node->get<double>())) return path;
    if (node->is_object()) {
      for (const auto& item : node->items())
        pending.emplace_back(&item.value(), path + "." + item.key());
    } else if (node->is_array()) {
      for (std::size_t index = 0; index < node->size(); ++index) {
        pending.emplace_back(&(*node)[index], path + "[" + std::to_string(index) + "]");
      }
    }
  }
  return "";
}

}  // namespace standoff::fuzz

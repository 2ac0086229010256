#pragma once
// What the scenario reader says of a TOML text: its one-line error (or "(no error)"), or the
// warnings of a text that parses. Shared by the tests of user mistakes in tests/io.
#include <string>
#include <vector>

#include "standoff/error.hpp"
#include "standoff/io/scenario_file.hpp"

namespace standoff::testing {

inline std::string error_of(const std::string& text) {
  try {
    parse_scenario_toml(text, "user.toml");
  } catch (const Error& error) {
    return error.what();
  }
  return "(no error)";
}

inline std::vector<std::string> warnings_of(const std::string& text) {
  std::vector<std::string> warnings;
  parse_scenario_toml(text, "user.toml", warnings);
  return warnings;
}

}  // namespace standoff::testing

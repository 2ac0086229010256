#pragma once
// Runs the built `standoff` executable and captures its exit status and output.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace standoff::testing {

struct CliResult {
  int status = -1;
  std::string output;  // stdout and stderr together
};

inline CliResult run_cli(const std::string& arguments) {
  const std::string command = std::string(STANDOFF_CLI) + " " + arguments + " 2>&1";
  CliResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe))
    result.output += buffer.data();
  const int status = ::pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// A fresh, empty scratch folder unique to this process and name.
inline std::filesystem::path scratch_directory(const std::string& name) {
  auto path = std::filesystem::temp_directory_path() /
              ("standoff-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(path);
  return path;
}

// The whole content of a text file ("" if it cannot be read).
inline std::string read_text_file(const std::filesystem::path& path) {
  std::ifstream stream(path);
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

// A CSV whose quoted fields hold no commas, as columns of text keyed by the header's names
// (a short row's missing fields are empty).
inline std::map<std::string, std::vector<std::string>> read_csv(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  std::vector<std::string> names;
  std::istringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<std::string>> columns;
  while (std::getline(lines, line)) {
    std::istringstream row(line);
    std::size_t i = 0;
    for (std::string field; i < names.size(); ++i) {
      if (!std::getline(row, field, ',')) field.clear();
      columns[names[i]].push_back(field);
    }
  }
  return columns;
}

inline int count_lines(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n';
  return lines;
}

}  // namespace standoff::testing

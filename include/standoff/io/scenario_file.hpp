#pragma once
// Scenario files (docs/scenario-files.md): TOML in, JSON out, one validating parser. This is
// file io over the Scenario struct of standoff/scenario.hpp.
//
// TOML is converted in memory, node by node, into nlohmann::json (so `inf` and `nan` survive:
// the in-memory tree holds them, only JSON text cannot) and read by the same parser that
// Python dictionaries reach through parse_scenario_json. Every problem is reported before
// anything runs, as an InputError whose message names the key path ("aircraft[2].
// speed_limits_mps", 1-based aircraft index), the value and what is allowed; unknown keys get
// a "did you mean" suggestion. Range checks are Scenario::validate()'s, so a C++ struct, a
// Python dict and a TOML file with the same mistake get the same message.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "standoff/scenario.hpp"

namespace standoff {

// Parses and validates a scenario written in TOML. Messages start with "<source_name>:<line>:
// <column>: " pointing at the offending key (or its section when the key is missing); broken
// TOML gives "<source_name>:<line>:<column>: <toml++ description>". Throws InputError, or
// InfeasibleError when the target (relative to the wind) is at least as fast as an aircraft can
// fly.
Scenario parse_scenario_toml(std::string_view text, std::string_view source_name = "scenario");
// The same, also returning the settings that are legal but probably unintended (a degree key
// given a radian value, a standoff the turn limit holds only at some speeds, ...), one located
// line each ("<source>:<line>:<col>: <key> = <value>: <why>"). The CLI prints them on stderr
// and records them in run.json under "warnings".
Scenario parse_scenario_toml(std::string_view text, std::string_view source_name,
                             std::vector<std::string>& warnings);

// Reads and parses a TOML scenario file; the path is the source name of the messages. An
// unreadable file throws InputError naming the path.
Scenario load_scenario(const std::filesystem::path& path);
Scenario load_scenario(const std::filesystem::path& path, std::vector<std::string>& warnings);

// The same parser over a JSON tree (what Python dictionaries are converted to): same keys, same
// defaults, same messages. Sigmas may be +inf as a number or as the string "inf". Messages
// start with "<source_name>: " (nothing when source_name is empty).
Scenario parse_scenario_json(const nlohmann::json& tree, std::string_view source_name = "scenario");
Scenario parse_scenario_json(const nlohmann::json& tree, std::string_view source_name,
                             std::vector<std::string>& warnings);

// The scenario as resolved: every default filled in, the file's key names, degrees where the
// file uses degrees; an infinite sigma is written as the string "inf". parse_scenario_json
// accepts it back and gives the same scenario (degrees are written so that they convert back
// to the same radians whenever a double allows it). Does not validate.
nlohmann::json scenario_to_json(const Scenario& scenario);

// The resolved scenario (scenario_to_json's tree) as TOML text that parse_scenario_toml and
// `standoff simulate` read back into the same scenario: shortest round-trip numbers, an infinite
// sigma as the TOML float inf, one [[aircraft]] table per aircraft. `header` is written first as
// comment lines (each prefixed with "# "; empty: none). Does not validate.
std::string scenario_to_toml(const Scenario& scenario, std::string_view header = {});

// A scenario tree (a scenario file's sections as JSON, as the file gave them: on-orbit starts,
// wind from a compass direction, ...) as TOML text in the same form as scenario_to_toml: the
// sections present, in the order of docs/scenario-files.md. `standoff recommend` writes its
// recommended.toml this way, so the file keeps the user's own keys. Does not validate.
std::string scenario_tree_to_toml(const nlohmann::json& tree, std::string_view header = {});
// A TOML document as the JSON tree the readers take (inf and nan kept), with where each node
// starts, keyed by its key path ("aircraft[2].position_m", 1-based array indices). Other files
// built on scenarios (sweep specs, studies/) read TOML through it so that their messages are
// located the same way.
struct TomlTree {
  nlohmann::json tree;
  std::string source_name;
  std::unordered_map<std::string, std::pair<std::uint32_t, std::uint32_t>> locations;

  // "<source>:<line>:<column>: " of key_path or of its nearest located parent; "<source>: "
  // when none is located ("" when source_name is empty too).
  std::string prefix(std::string_view key_path) const;
};

// Parses TOML text; broken TOML throws InputError "<source>:<line>:<column>: <description>".
TomlTree parse_toml_tree(std::string_view text, std::string_view source_name);

// A scenario tree's file references are relative to the folder of the file they were read from
// ([terrain] elevation_file); a tree that is parsed again elsewhere (a sweep's cases, recommend's
// recommended.toml) keeps them readable when they are made absolute first, against `folder`.
// Leaves absolute paths and trees without such references unchanged.
void make_file_references_absolute(nlohmann::json& tree, const std::filesystem::path& folder);

// The whole content of a text file; InputError naming `what` (e.g. "scenario file") and the path
// when it is a folder, missing or unreadable.
std::string read_text_file(const std::filesystem::path& path, std::string_view what);

// User text for a message (string values, keys, a parser's description of what it stopped at)
// with control characters escaped as in JSON ("\n", "\u0001"), so that every message is one
// line. Idempotent: its output has no control characters.
std::string printable(std::string_view text);

}  // namespace standoff

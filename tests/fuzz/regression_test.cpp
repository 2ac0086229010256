// Replays the inputs the fuzzers found (fuzz/regression/<harness>/) and the seed scenarios
// through each harness's contract (fuzz/contract.hpp), in every build: a bug the fuzzer found
// stays fixed even where libFuzzer is not available.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "contract.hpp"
#include "standoff/io/scenario_file.hpp"

namespace standoff {
namespace {

std::vector<std::filesystem::path> files_in(const std::filesystem::path& folder,
                                            const std::string& extension = "") {
  std::vector<std::filesystem::path> files;
  if (!std::filesystem::is_directory(folder)) return files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (!entry.is_regular_file()) continue;
    if (!extension.empty() && entry.path().extension() != extension) continue;
    files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream contents;
  contents << file.rdbuf();
  return contents.str();
}

const std::filesystem::path source_dir{STANDOFF_SOURCE_DIR};

// The regression inputs include simulation findings: replay with the simulation on.
[[maybe_unused]] const bool simulating = [] {
  fuzz::set_scenario_simulation(true);
  return true;
}();

// Every harness in fuzz/CMakeLists.txt: its regression inputs keep its contract.
#define X(name)                                                              \
  TEST(FuzzRegression, name##_RegressionInputsKeepTheContract) {             \
    const auto files = files_in(source_dir / "fuzz" / "regression" / #name); \
    for (const auto& path : files) {                                         \
      SCOPED_TRACE(path.string());                                           \
      EXPECT_EQ(fuzz::check_##name##_input(read_bytes(path)), "");           \
    }                                                                        \
  }
#include "harnesses.inc"
#undef X

TEST(FuzzRegression, ScenarioHarnessHasRegressionInputs) {
  EXPECT_FALSE(files_in(source_dir / "fuzz" / "regression" / "scenario").empty())
      << "fuzz/regression/scenario/ holds the inputs the scenario fuzzer found";
}

TEST(FuzzRegression, ExamplesKeepTheScenarioContract) {
  const auto files = files_in(source_dir / "examples", ".toml");
  ASSERT_GE(files.size(), 5u);
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    EXPECT_EQ(fuzz::check_scenario_input(read_bytes(path)), "");
  }
}

TEST(FuzzRegression, SweepHarnessHasRegressionInputs) {
  EXPECT_FALSE(files_in(source_dir / "fuzz" / "regression" / "sweep").empty())
      << "fuzz/regression/sweep/ holds the limit cases of the sweep spec reader";
}

// The sweep example (an inline base: the fuzzer reads no base file) keeps the contract; a small
// spec is parsed and planned; a spec of 1e12 cases is refused in one line, which the contract
// accepts; a base file is refused (no folder to read it from).
TEST(FuzzRegression, SweepContractOnExamplesAndRefusals) {
  EXPECT_EQ(fuzz::check_sweep_input(read_bytes(source_dir / "examples" / "sweep_fig11.toml")), "");
  std::string small = read_bytes(source_dir / "examples" / "sweep_fig11.toml");
  small = small.substr(0, small.find("[[axis]]")) +
          "[[axis]]\nkey = \"policy.name\"\nvalues = [\"gvf\", \"rad\", \"nope\"]\n";
  EXPECT_EQ(fuzz::check_sweep_input(small), "");
  EXPECT_EQ(fuzz::check_sweep_input(read_bytes(source_dir / "fuzz" / "regression" / "sweep" /
                                               "product-1e12-four-axes.toml")),
            "");
  EXPECT_EQ(fuzz::check_sweep_input("base = \"fig3_gvf.toml\"\n"), "");
  EXPECT_EQ(fuzz::check_sweep_input(""), "");
  EXPECT_EQ(fuzz::check_sweep_input("[[axis]"), "");
}

// Inputs that are neither TOML nor JSON scenarios are refused with one-line messages, which the
// contract accepts; a multi-line message would not be (the check can fail).
TEST(FuzzRegression, ContractAcceptsOneLineRefusalsOnly) {
  EXPECT_EQ(fuzz::check_scenario_input(""), "");
  EXPECT_EQ(fuzz::check_scenario_input("[time"), "");
  EXPECT_EQ(fuzz::check_scenario_input("{\"time\": 1}"), "");
  EXPECT_EQ(fuzz::check_scenario_input("\xfe\xfe"), "");
  EXPECT_TRUE(fuzz::is_one_line("a = 1: must be > 0"));
  EXPECT_FALSE(fuzz::is_one_line("a = \"x\ny\": unknown"));
  EXPECT_FALSE(fuzz::is_one_line(""));
  EXPECT_EQ(fuzz::non_finite_path(nlohmann::json::parse(R"({"a": [1, 2]})"), "root"), "");
  nlohmann::json tree = nlohmann::json::parse(R"({"a": [1, "__nan__"]})");
  fuzz::substitute_non_finite(tree);
  EXPECT_EQ(fuzz::non_finite_path(tree, "root"), "root.a[1]");
}

// The structured inputs start from valid scenarios (else every edit would only test a refusal),
// and an edit does change them.
TEST(FuzzRegression, StructuredInputsStartFromValidScenarios) {
  ASSERT_GE(fuzz::structured_base_count(), 5u);
  for (std::size_t base = 0; base < fuzz::structured_base_count(); ++base) {
    SCOPED_TRACE("base scenario " + std::to_string(base));
    const std::string bytes{static_cast<char>(fuzz::structured_marker), static_cast<char>(base)};
    const nlohmann::json tree = fuzz::structured_scenario(bytes);
    ASSERT_TRUE(tree.is_object());
    EXPECT_NO_THROW(parse_scenario_json(tree));
    EXPECT_EQ(fuzz::check_scenario_input(bytes), "");
  }
  // Leaf 0 of base 0 (aircraft[0].altitude_m: the keys are sorted) set to the integer 7.
  const std::string edit{'\xff', '\x00', '\x40', '\x07', '\0', '\0', '\0', '\0', '\0', '\0', '\0'};
  EXPECT_EQ(fuzz::structured_scenario(edit)["aircraft"][0]["altitude_m"], 7);
}

}  // namespace
}  // namespace standoff

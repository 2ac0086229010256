#include "standoff/io/table.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "run_cli.hpp"
#include "standoff/error.hpp"

namespace standoff {
namespace {

using ::testing::HasSubstr;

TEST(Table, CsvRoundTripsDoublesExactly) {
  // Reference: shortest round-trip formatting must parse back to the same bits.
  const std::vector<double> values = {0.1, 1.0 / 3.0, 1e-300, 6.02214076e23, -0.0};
  Table table;
  table.add("value_m", values);
  std::istringstream csv(table.to_csv());
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "value_m");
  for (double expected : values) {
    std::getline(csv, line);
    EXPECT_EQ(std::stod(line), expected) << line;
  }
}

TEST(Table, WritesNonFiniteAndQuotesText) {
  Table table;
  table.add("policy", Table::TextColumn{"gvf", "a,b"})
      .add("x", Table::NumberColumn{std::numeric_limits<double>::infinity(), std::nan("")});
  EXPECT_EQ(table.to_csv(), "policy,x\ngvf,inf\n\"a,b\",nan\n");
}

TEST(Table, RejectsColumnsOfDifferentLength) {
  Table table;
  table.add("a", Table::NumberColumn{1.0, 2.0});
  EXPECT_THROW(table.add("b", Table::NumberColumn{1.0}), Error);
}

TEST(Table, AppendRequiresSameColumns) {
  Table a, b, c;
  a.add("x", Table::NumberColumn{1.0});
  b.add("x", Table::NumberColumn{2.0});
  c.add("y", Table::NumberColumn{2.0});
  a.append(b);
  EXPECT_EQ(a.numbers("x"), (std::vector<double>{1.0, 2.0}));
  EXPECT_THROW(a.append(c), Error);
}

TEST(Table, ArtifactWritesCsvAndJsonWithVersion) {
  const auto dir = testing::scratch_directory("artifact");
  prepare_output_directory(dir);
  Artifact artifact{"demo", {}, {{"sigma_hat", 0.1}}};
  artifact.table.add("x", Table::NumberColumn{1.0, 2.0});
  write_artifact(dir, artifact);
  EXPECT_EQ(testing::read_text_file(dir / "demo.csv"), "x\n1\n2\n");
  const auto json = nlohmann::json::parse(testing::read_text_file(dir / "demo.json"));
  EXPECT_EQ(json["sigma_hat"], 0.1);
  EXPECT_TRUE(json.contains("standoff_version"));
  EXPECT_EQ(json["rows"], 2);
  // Nothing but the two files: no temporary left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 2);
  std::filesystem::remove_all(dir);
}

TEST(Table, OutputDirectoryThatIsAFileIsRejected) {
  const auto path = testing::scratch_directory("file");
  std::ofstream(path) << "x";
  try {
    prepare_output_directory(path);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("--out"));
    EXPECT_THAT(error.what(), HasSubstr("not a folder"));
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace standoff

// make_file_references_absolute(): a scenario tree parsed again away from its file (a sweep's
// cases, recommend's recommended.toml) keeps its [terrain] elevation_file readable.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "standoff/io/scenario_file.hpp"

namespace standoff {
namespace {

TEST(FileReferences, ARelativeElevationFileBecomesAbsoluteAgainstTheScenarioFolder) {
  nlohmann::json tree = {{"terrain", {{"elevation_file", "../dem/ridge.tif"}}}};
  make_file_references_absolute(tree, "/data/missions/a");
  EXPECT_EQ(tree["terrain"]["elevation_file"], "/data/missions/dem/ridge.tif");
}

TEST(FileReferences, AbsolutePathsAndTreesWithoutTerrainAreLeftAlone) {
  nlohmann::json absolute = {{"terrain", {{"elevation_file", "/srv/dem.tif"}}}};
  make_file_references_absolute(absolute, "/elsewhere");
  EXPECT_EQ(absolute["terrain"]["elevation_file"], "/srv/dem.tif");
  const nlohmann::json plain = {{"time", {{"steps", 10}}}, {"policy", {{"name", "gvf"}}}};
  nlohmann::json copy = plain;
  make_file_references_absolute(copy, "/elsewhere");
  EXPECT_EQ(copy, plain);
  nlohmann::json odd = {{"terrain", 3}};  // not a table: the reader reports it, not this
  make_file_references_absolute(odd, "/elsewhere");
  EXPECT_EQ(odd["terrain"], 3);
}

TEST(FileReferences, ARelativeFolderGivesAnAbsolutePath) {
  nlohmann::json tree = {{"terrain", {{"elevation_file", "dem.tif"}}}};
  make_file_references_absolute(tree, "examples");
  const std::filesystem::path result(tree["terrain"]["elevation_file"].get<std::string>());
  EXPECT_TRUE(result.is_absolute());
  EXPECT_EQ(result, (std::filesystem::current_path() / "examples" / "dem.tif").lexically_normal());
}

}  // namespace
}  // namespace standoff

// The reader keeps the grids of the last few terrains it loaded (a sweep parses its base once
// per case): an exact match — the same file unchanged, site and area — shares the grid; a
// changed file or another area loads again.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "standoff/io/scenario_file.hpp"
#include "standoff/scenario.hpp"
#include "standoff/terrain/elevation.hpp"

namespace standoff {
namespace {

const std::filesystem::path kExample =
    std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples" / "terrain_ridge.toml";

TEST(TerrainCache, TheSameTerrainOverTheSameAreaIsLoadedOnce) {
  const Scenario first = load_scenario(kExample);
  const Scenario second = load_scenario(kExample);
  ASSERT_TRUE(first.terrain && first.terrain->grid);
  EXPECT_EQ(first.terrain->grid.get(), second.terrain->grid.get());
}

TEST(TerrainCache, AnotherAreaOrAChangedFileLoadsAgain) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "standoff-terrain-cache-test";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const std::filesystem::path dem = folder / "terrain_ridge_dem.tif";
  std::filesystem::copy_file(kExample.parent_path() / "terrain_ridge_dem.tif", dem);
  std::ifstream in(kExample);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const Scenario original = parse_scenario_toml(text, (folder / "a.toml").string());
  // A larger standoff needs a larger area: a grid of its own.
  std::string wider = text;
  const std::string from = "standoff_m = 1500";
  ASSERT_NE(wider.find(from), std::string::npos);
  wider.replace(wider.find(from), from.size(), "standoff_m = 1700");
  const Scenario other = parse_scenario_toml(wider, (folder / "b.toml").string());
  EXPECT_NE(original.terrain->grid.get(), other.terrain->grid.get());
  // The same file rewritten (a new modification time): loaded again.
  std::filesystem::last_write_time(
      dem, std::filesystem::last_write_time(dem) + std::chrono::seconds(5));
  const Scenario again = parse_scenario_toml(text, (folder / "a.toml").string());
  EXPECT_NE(original.terrain->grid.get(), again.terrain->grid.get());
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace standoff

// End-to-end tests of `standoff reproduce` through the built executable.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_cli.hpp"

namespace standoff::testing {
namespace {

using ::testing::HasSubstr;

TEST(ReproduceCli, WritesFig5Fig6Fig7Tables) {
  const auto dir = scratch_directory("reproduce");
  const auto result =
      run_cli("reproduce --no-render --out " + dir.string() + " --only fig5,fig6,fig7");
  ASSERT_EQ(result.status, 0) << result.output;
  const std::string fig5 = read_text_file(dir / "fig5.csv");
  EXPECT_EQ(fig5.substr(0, fig5.find('\n')), "sigma_hat,r_hat,gamma_hat_rad,eta_hat");
  EXPECT_EQ(count_lines(fig5), 1 + 3 * 101 * 101);  // header + 3 surfaces of 101 x 101
  const std::string fig6 = read_text_file(dir / "fig6.csv");
  EXPECT_EQ(fig6.substr(0, fig6.find('\n')), "sigma_hat,x,J_r,J_gamma");
  const std::string fig7 = read_text_file(dir / "fig7.csv");
  EXPECT_EQ(fig7.substr(0, fig7.find('\n')), "sigma_hat,J_r_min,J_gamma_min");
  EXPECT_EQ(count_lines(fig7), 1 + 201);
  const auto record = nlohmann::json::parse(read_text_file(dir / "fig5.json"));
  EXPECT_TRUE(record.contains("standoff_version"));
  EXPECT_EQ(record["sigma_hat"].size(), 3u);
  std::filesystem::remove_all(dir);
}

TEST(ReproduceCli, UnknownArtifactIsOneLineExit2AndWritesNothing) {
  const auto dir = scratch_directory("unknown");
  const auto result = run_cli("reproduce --no-render --out " + dir.string() + " --only fig5,fig99");
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(count_lines(result.output), 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr("fig99"));
  EXPECT_FALSE(std::filesystem::exists(dir / "fig5.csv"));
}

TEST(ReproduceCli, ImpossibleGridSizeIsRejected) {
  const auto dir = scratch_directory("grid");
  const auto result =
      run_cli("reproduce --no-render --out " + dir.string() + " --only fig5 --surface-points 1");
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(count_lines(result.output), 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr("--surface-points = 1: must be an integer from 2 to 501"));
  EXPECT_FALSE(std::filesystem::exists(dir / "fig5.csv"));
}

TEST(ReproduceCli, UnwritableFolderIsRejected) {
  const auto result = run_cli("reproduce --no-render --out /proc/standoff-no --only fig7");
  EXPECT_EQ(result.status, 2);
  EXPECT_EQ(count_lines(result.output), 1) << result.output;
  EXPECT_THAT(result.output, HasSubstr("--out"));
}

TEST(ReproduceCli, AFileThatCannotBeWrittenIsAnIoErrorExit4) {
  // An I/O failure, not bad input: the folder is fine, but fig7.csv's name is taken by a folder,
  // so the atomic rename of the finished table onto it fails (docs/design.md: exit 4).
  const auto dir = scratch_directory("io-error");
  std::filesystem::create_directories(dir / "fig7.csv");
  const auto result = run_cli("reproduce --no-render --out " + dir.string() + " --only fig7");
  EXPECT_EQ(result.status, 4) << result.output;
  EXPECT_THAT(result.output, HasSubstr("cannot write"));
  EXPECT_THAT(result.output, HasSubstr("fig7.csv"));
}

TEST(ReproduceCli, MissingOutIsAUsageError) {
  const auto result = run_cli("reproduce --only fig7");
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.output, HasSubstr("--out"));
}

TEST(ReproduceCli, HelpListsEveryArtifactWithUnits) {
  const auto result = run_cli("reproduce --help");
  EXPECT_EQ(result.status, 0);
  for (const char* name :
       {"fig3", "table1", "sec4", "fig5", "fig6", "fig7", "fig8", "fig9", "fig10", "fig11"}) {
    EXPECT_THAT(result.output, HasSubstr(name));
  }
  const auto top = run_cli("--help");
  EXPECT_EQ(top.status, 0);
  EXPECT_THAT(top.output, HasSubstr("sigma_hat"));
  EXPECT_THAT(top.output, HasSubstr("simulate"));
}

}  // namespace
}  // namespace standoff::testing

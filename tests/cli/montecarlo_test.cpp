// End-to-end tests of `standoff montecarlo` through the built executable: the three outputs,
// thread-count determinism of the files, and exit status 2 with one line for bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace standoff::testing {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kExamples = std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples";

std::string header(const std::string& csv) { return csv.substr(0, csv.find('\n')); }

std::string fig3() { return (kExamples / "fig3_gvf.toml").string(); }

TEST(MonteCarloCli, WritesTheTablesAndRunJson) {
  const auto dir = scratch_directory("montecarlo");
  const auto result = run_cli("montecarlo " + fig3() + " --runs 40 --seed 1 --estimator ekf " +
                              "--init measurements --out " + dir.string());
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_THAT(result.output, HasSubstr("montecarlo: 40 runs of ekf"));
  const std::string table = read_text_file(dir / "montecarlo.csv");
  EXPECT_EQ(header(table),
            "k,t_s,rmse_position_m,crlb_position_m,rmse_velocity_mps,crlb_velocity_mps,anees,"
            "anees_lower_95,anees_upper_95,runs_diverged,runs_estimated,rmse_position_se_m,"
            "rmse_velocity_se_mps");
  EXPECT_EQ(count_lines(table), 1 + 450);
  const std::string runs = read_text_file(dir / "runs.csv");
  EXPECT_EQ(header(runs),
            "run,final_position_error_m,final_velocity_error_mps,final_nees,diverged,"
            "first_diverged_epoch");
  EXPECT_EQ(count_lines(runs), 1 + 40);
  EXPECT_FALSE(std::filesystem::exists(dir / ".runs.csv.part"));
  const auto run = nlohmann::json::parse(read_text_file(dir / "run.json"));
  EXPECT_EQ(run["runs"], 40);
  EXPECT_EQ(run["seed"], 1);
  EXPECT_EQ(run["estimator"]["name"], "ekf");
  EXPECT_EQ(run["estimator"]["init"], "measurements");
  EXPECT_EQ(run["totals"]["final_epoch"]["k"], 450);
  EXPECT_TRUE(run["scenario"].contains("sensor"));
  std::filesystem::remove_all(dir);
}

TEST(MonteCarloCli, FilesAreIdenticalForAnyThreadCount) {
  const auto one = scratch_directory("montecarlo-t1");
  const auto two = scratch_directory("montecarlo-t2");
  for (const auto& [dir, threads] : {std::pair{one, 1}, std::pair{two, 2}}) {
    const auto result = run_cli("montecarlo " + fig3() + " --runs 130 --seed 5 --threads " +
                                std::to_string(threads) + " --out " + dir.string());
    ASSERT_EQ(result.status, 0) << result.output;
  }
  EXPECT_EQ(read_text_file(one / "montecarlo.csv"), read_text_file(two / "montecarlo.csv"));
  EXPECT_EQ(read_text_file(one / "runs.csv"), read_text_file(two / "runs.csv"));
  std::filesystem::remove_all(one);
  std::filesystem::remove_all(two);
}

struct BadArguments {
  const char* name;
  std::string arguments;
  const char* message;
};

TEST(MonteCarloCli, BadInputExitsTwoWithOneLine) {
  const auto dir = scratch_directory("montecarlo-bad");
  const std::string noisy = (kExamples / "process_noise_gvf.toml").string();
  const BadArguments cases[] = {
      {"zero runs", fig3() + " --runs 0 --seed 1", "--runs = 0: must be an integer >= 1"},
      {"negative seed", fig3() + " --runs 5 --seed -3", "--seed = -3: must be an integer in"},
      {"unknown estimator", fig3() + " --runs 5 --seed 1 --estimator kalman",
       "--estimator = kalman: must be ekf, ukf, mle, pf, ekf_augmented or ekf_schmidt"},
      {"unknown init", fig3() + " --runs 5 --seed 1 --init guess",
       "--init = guess: must be prior or measurements"},
      {"mle with process noise", noisy + " --runs 5 --seed 1 --estimator mle",
       "--estimator = mle: needs a deterministic target"},
      {"zero threads", fig3() + " --runs 5 --seed 1 --threads 0",
       "--threads = 0: must be an integer in [1, 256]"},
      {"zero particles", fig3() + " --runs 5 --seed 1 --estimator pf --particles 0",
       "--particles = 0: must be an integer in [1, 10000000] (each particle costs 88 bytes"},
      {"too many particles", fig3() + " --runs 5 --seed 1 --estimator pf --particles 20000000",
       "--particles = 20000000: must be an integer in [1, 10000000]"},
      {"particles without pf", fig3() + " --runs 5 --seed 1 --particles 500",
       "--particles = 500: applies to --estimator pf only"},
  };
  for (const BadArguments& c : cases) {
    const auto result = run_cli("montecarlo " + c.arguments + " --out " + dir.string());
    EXPECT_EQ(result.status, 2) << c.name << ": " << result.output;
    EXPECT_THAT(result.output, HasSubstr(c.message)) << c.name;
    EXPECT_EQ(count_lines(result.output), 1) << c.name << ": " << result.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "run.json")) << c.name;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace standoff::testing

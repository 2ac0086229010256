// `standoff sweep`: a real sweep process killed with SIGKILL and resumed gives the uninterrupted
// table; --export; MPI (2 processes) against serial; Fig. 11 through a sweep spec against
// `standoff reproduce --only fig11`; bad specs exit 2 with a located message.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "run_cli.hpp"

namespace standoff::testing {
namespace {

using ::testing::HasSubstr;

const std::string kFig3Gvf = std::string(STANDOFF_SOURCE_DIR) + "/examples/fig3_gvf.toml";

std::filesystem::path write_spec(const std::filesystem::path& dir, const std::string& body) {
  std::filesystem::create_directories(dir);
  const auto path = dir / "spec.toml";
  std::ofstream(path) << "base = \"" << kFig3Gvf << "\"\n" << body;
  return path;
}

// results.csv without its last column (seconds, the only one that differs between runs).
std::string without_seconds(const std::string& csv) {
  std::istringstream lines(csv);
  std::string line, out;
  while (std::getline(lines, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

long long stored_rows(const std::filesystem::path& database) {
  sqlite3* db = nullptr;
  long long rows = 0;
  if (sqlite3_open_v2(database.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT count(*) FROM cases", -1, &statement, nullptr) ==
            SQLITE_OK &&
        sqlite3_step(statement) == SQLITE_ROW) {
      rows = sqlite3_column_int64(statement, 0);
    }
    sqlite3_finalize(statement);
  }
  sqlite3_close(db);
  return rows;
}

const std::string kLongSweep = R"(
metrics = ["final_eta_hat", "final_rho_max_m", "min_range_m", "time_to_rho_max_s:5"]
[[axis]]
key = "policy.separation_deg"
linspace = [0, 180, 1200]
[[axis]]
key = "time.steps"
values = [1000]
)";

TEST(SweepCli, KilledMidRunAndResumedEqualsAnUninterruptedRun) {
  const auto dir = scratch_directory("sweep-kill");
  const auto spec = write_spec(dir, kLongSweep);
  const CliResult reference =
      run_cli("sweep " + spec.string() + " --out " + (dir / "reference").string() + " --threads 2");
  ASSERT_EQ(reference.status, 0) << reference.output;

  const auto out = dir / "killed";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(STANDOFF_CLI, STANDOFF_CLI, "sweep", spec.c_str(), "--out", out.c_str(), "--threads",
            "1", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it as soon as a first batch is committed.
  long long rows = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (rows == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    rows = stored_rows(out / "results.sqlite");
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  const long long at_kill = stored_rows(out / "results.sqlite");
  EXPECT_GT(at_kill, 0);
  EXPECT_LT(at_kill, 1200) << "the sweep finished before it could be killed";
  EXPECT_FALSE(std::filesystem::exists(out / "run.json"));  // nothing vouches for a partial run

  // Without --resume the folder is refused; with it only the missing cases run.
  const CliResult refused = run_cli("sweep " + spec.string() + " --out " + out.string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.output, HasSubstr("pass --resume"));
  const CliResult resumed =
      run_cli("sweep " + spec.string() + " --out " + out.string() + " --resume --threads 2");
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("resuming: " + std::to_string(at_kill) + " stored"));
  EXPECT_EQ(stored_rows(out / "results.sqlite"), 1200);
  const std::string expected = read_text_file(dir / "reference" / "results.csv");
  EXPECT_EQ(count_lines(expected), 1201);
  EXPECT_EQ(without_seconds(read_text_file(out / "results.csv")), without_seconds(expected));
  std::filesystem::remove_all(dir);
}

TEST(SweepCli, ExportProgressAndErrors) {
  const auto dir = scratch_directory("sweep-export");
  const auto spec = write_spec(dir, R"(
metrics = ["final_eta_hat", "placed_steps"]
[[axis]]
key = "policy.name"
values = ["gvf", "rad", "ideal"]
[[axis]]
key = "policy.standoff_m"
values = [300, -1]
)");
  const auto out = dir / "out";
  const CliResult run =
      run_cli("sweep " + spec.string() + " --out " + out.string() + " --progress");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_THAT(run.output, HasSubstr("sweep: 6 cases (3 invalid)"));
  EXPECT_THAT(run.output, HasSubstr("sweep: 6/6 cases"));
  EXPECT_THAT(run.output, HasSubstr("3 failed"));
  const std::string csv = read_text_file(out / "results.csv");
  EXPECT_THAT(csv, HasSubstr("case,status,policy.name,policy.standoff_m,final_eta_hat,placed_steps,"
                             "error,seconds\n"));
  EXPECT_THAT(csv, HasSubstr("1,invalid,gvf,-1,nan,nan,"));
  EXPECT_TRUE(std::filesystem::exists(out / "run.json"));
  std::filesystem::remove(out / "results.csv");
  const CliResult exported = run_cli("sweep --export " + out.string());
  ASSERT_EQ(exported.status, 0) << exported.output;
  EXPECT_EQ(read_text_file(out / "results.csv"), csv);  // the same table, seconds included

  const auto bad = write_spec(dir / "bad", "[[axis]]\nkey = \"policy.name\"\nvalue = [\"gvf\"]\n");
  const CliResult refused =
      run_cli("sweep " + bad.string() + " --out " + (dir / "bad_out").string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_THAT(refused.output, HasSubstr("spec.toml:4:9: axis[1].value = "));
  EXPECT_THAT(refused.output, HasSubstr("did you mean \"values\""));
  EXPECT_EQ(run_cli("sweep --export " + (dir / "nothing").string()).status, 2);
  std::filesystem::remove_all(dir);
}

std::map<std::string, double> eta_by_case(const std::string& csv, const std::string& policy_column,
                                          const std::string& separation_column,
                                          const std::string& sigma_column) {
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  std::vector<std::string> names;
  {
    std::istringstream header(line);
    std::string name;
    while (std::getline(header, name, ',')) names.push_back(name);
  }
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
  };
  std::map<std::string, double> values;
  while (std::getline(lines, line)) {
    std::vector<std::string> fields;
    std::istringstream row(line);
    std::string field;
    while (std::getline(row, field, ',')) fields.push_back(field);
    const std::string key = fields[column(policy_column)] + "|" +
                            fields[column(separation_column)] + "|" + fields[column(sigma_column)];
    values[key] = std::stod(
        fields[column("eta_hat") < names.size() ? column("eta_hat") : column("final_eta_hat")]);
  }
  return values;
}

TEST(SweepCli, Fig11SpecReproducesReproducesFig11) {
  const auto dir = scratch_directory("sweep-fig11");
  const CliResult paper =
      run_cli("reproduce --only fig11 --no-render --out " + (dir / "paper").string());
  ASSERT_EQ(paper.status, 0) << paper.output;
  const CliResult sweep =
      run_cli("sweep " + std::string(STANDOFF_SOURCE_DIR) +
              "/examples/sweep_fig11.toml --threads 2 --out " + (dir / "sweep").string());
  ASSERT_EQ(sweep.status, 0) << sweep.output;
  const auto expected = eta_by_case(read_text_file(dir / "paper" / "fig11.csv"), "policy",
                                    "separation_deg", "sigma_hat");
  const auto actual = eta_by_case(read_text_file(dir / "sweep" / "results.csv"), "policy.name",
                                  "policy.separation_deg", "sensor.sigma_hat");
  ASSERT_EQ(expected.size(), 606u);
  ASSERT_EQ(actual.size(), expected.size());
  for (const auto& [key, eta] : expected) {
    ASSERT_TRUE(actual.count(key)) << key;
    // fig11 evaluates the information basis over one trajectory per policy and start; the sweep
    // runs the information filter per case, and its on-orbit start is exact at 90° where fig11's
    // cos(π/2) leaves 1.8e-14 m. The two agree to 1e-8 relative (measured: ~1e-12).
    EXPECT_NEAR(actual.at(key), eta, 1e-8 * eta) << key;
  }
  std::filesystem::remove_all(dir);
}

#ifdef STANDOFF_MPIEXEC
TEST(SweepCli, TwoMpiProcessesGiveTheSerialTable) {
  const auto dir = scratch_directory("sweep-mpi");
  const auto spec = write_spec(dir, R"(
metrics = ["final_eta_hat", "final_rho_max_m", "min_range_m", "max_standoff_violation_m"]
[[axis]]
key = "policy.name"
values = ["gvf", "gvf_rad", "rad"]
[[axis]]
key = "policy.separation_deg"
linspace = [0, 180, 40]
)");
  const CliResult serial =
      run_cli("sweep " + spec.string() + " --out " + (dir / "serial").string());
  ASSERT_EQ(serial.status, 0) << serial.output;
  // run_cli's command line, launched by mpirun.
  CliResult mpi;
  {
    // OpenMPI's own allocations at exit are not ours: no leak report in the sanitizer build.
    const std::string command = "ASAN_OPTIONS=detect_leaks=0 " + std::string(STANDOFF_MPIEXEC) +
                                " --oversubscribe --allow-run-as-root -np 2 " + STANDOFF_CLI +
                                " sweep " + spec.string() + " --out " + (dir / "mpi").string() +
                                " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, pipe)) mpi.output += buffer;
    const int status = ::pclose(pipe);
    mpi.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  ASSERT_EQ(mpi.status, 0) << mpi.output;
  EXPECT_THAT(mpi.output, HasSubstr("2 MPI processes"));
  const std::string expected = read_text_file(dir / "serial" / "results.csv");
  EXPECT_EQ(count_lines(expected), 121);
  EXPECT_EQ(without_seconds(read_text_file(dir / "mpi" / "results.csv")),
            without_seconds(expected));
  std::filesystem::remove_all(dir);
}
#endif

}  // namespace
}  // namespace standoff::testing

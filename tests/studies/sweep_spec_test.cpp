// Sweep specs: axes, zip groups, metrics, [montecarlo], located errors; the expansion into cases
// and their validation (studies/sweep_spec.hpp, studies/sweep.hpp).
#include "standoff/studies/sweep_spec.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "run_cli.hpp"
#include "standoff/error.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/studies/sweep.hpp"

namespace standoff::studies {
namespace {

using ::testing::HasSubstr;

const std::string kBase =
    std::string("base = \"") + STANDOFF_SOURCE_DIR + "/examples/fig3_gvf.toml\"\n";

SweepSpec parse(const std::string& text) {
  return parse_sweep_spec(text, "sweep.toml", std::filesystem::path("."));
}

std::string error_of(const std::string& text) {
  try {
    plan_sweep(parse(text));
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(SweepSpec, AxesCombineAsACartesianProductFirstSlowest) {
  const SweepPlan plan = plan_sweep(parse(kBase + R"(
[[axis]]
key = "policy.name"
values = ["gvf", "rad"]
[[axis]]
key = "policy.separation_deg"
linspace = [0, 90, 3]
)"));
  ASSERT_EQ(plan.cases.size(), 6u);
  // The base's gvf gains (phase_gain) are dropped for rad, which has no such key.
  for (const SweepCase& c : plan.cases) EXPECT_TRUE(c.scenario) << c.error;
  EXPECT_EQ(plan.axis_columns, (std::vector<std::string>{"policy.name", "policy.separation_deg"}));
  EXPECT_EQ(plan.cases[0].values[0], "gvf");
  EXPECT_EQ(plan.cases[2].values[1], 90.0);
  EXPECT_EQ(plan.cases[3].values[0], "rad");
  EXPECT_EQ(plan.cases[4].values[1], 45.0);
  ASSERT_TRUE(plan.cases[5].scenario);
  EXPECT_EQ(plan.cases[5].scenario->policy.name, "rad");
  // Degrees as the scenario reader converts them (value · π/180).
  EXPECT_EQ(plan.cases[5].scenario->policy.separation_rad, 90.0 * M_PI / 180.0);
}

TEST(SweepSpec, LinspaceAndLogspaceHaveExactEndsAndTheFig11Spacing) {
  const SweepSpec spec = parse(kBase + R"(
[[axis]]
key = "sensor.sigma_hat"
logspace = [0.01, 100, 101]
[[axis]]
key = "time.step_s"
linspace = [0.5, 1.5, 4]
)");
  const auto& sigma = spec.dimensions[0].axes[0].values;
  ASSERT_EQ(sigma.size(), 101u);
  // Reference: paper::fig11's own formula, 10^(−2 + 4 i/(n − 1)) with the ends exact.
  for (int i = 0; i < 101; ++i) {
    const double expected = i == 0 ? 1e-2 : i == 100 ? 1e2 : std::pow(10.0, -2.0 + 4.0 * i / 100);
    EXPECT_EQ(sigma[static_cast<std::size_t>(i)].get<double>(), expected) << i;
  }
  const auto& step = spec.dimensions[1].axes[0].values;
  EXPECT_EQ(step.front().get<double>(), 0.5);
  EXPECT_EQ(step.back().get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(step[1].get<double>(), 0.5 + 1.0 / 3.0);
}

TEST(SweepSpec, ZipGroupsVaryTogether) {
  const SweepPlan plan = plan_sweep(parse(kBase + R"(
[[axis]]
key = "policy.name"
values = ["gvf", "gvf_rad"]
[[zip]]
[[zip.axis]]
key = "sensor.range_sigma_m"
values = [10, 20, 40]
[[zip.axis]]
key = "sensor.bearing_sigma_deg"
values = [0.5, 1, 2]
)"));
  ASSERT_EQ(plan.cases.size(), 6u);
  for (const SweepCase& c : plan.cases) {
    ASSERT_TRUE(c.scenario) << c.error;
    // σ_R / σ_θ fixed: σ̂ is the same in every case.
    EXPECT_NEAR(c.scenario->sensor.range_sigma_m / c.scenario->sensor.bearing_sigma_rad,
                20.0 / (M_PI / 180.0), 1e-9);
  }
  EXPECT_THAT(error_of(kBase + R"(
[[zip]]
[[zip.axis]]
key = "sensor.range_sigma_m"
values = [10, 20, 40]
[[zip.axis]]
key = "sensor.bearing_sigma_deg"
values = [0.5, 1]
)"),
              HasSubstr("zip[1].axis[2]"));
}

TEST(SweepSpec, SigmaHatSetsTheRangeNoiseFromTheCasesStandoff) {
  const SweepPlan plan = plan_sweep(parse(kBase + R"(
[[axis]]
key = "policy.standoff_m"
values = [300, 600]
[[axis]]
key = "sensor.sigma_hat"
values = [0.1, 0]
)"));
  ASSERT_EQ(plan.cases.size(), 4u);
  // σ_R = r_min σ_θ / σ̂ (docs/design.md), with the case's own r_min; σ̂ = 0 is bearings only.
  EXPECT_DOUBLE_EQ(plan.cases[0].scenario->sensor.range_sigma_m, 300.0 * (M_PI / 180.0) / 0.1);
  EXPECT_TRUE(std::isinf(plan.cases[1].scenario->sensor.range_sigma_m));
  EXPECT_DOUBLE_EQ(plan.cases[2].scenario->sensor.range_sigma_m, 600.0 * (M_PI / 180.0) / 0.1);
}

TEST(SweepSpec, WildcardAndDegreeRadianTwins) {
  const SweepPlan plan = plan_sweep(parse(kBase + R"(
[[axis]]
key = "aircraft[*].nominal_speed_mps"
values = [18, 22]
[[axis]]
key = "policy.separation_rad"
values = [1.0]
)"));
  ASSERT_TRUE(plan.cases[1].scenario) << plan.cases[1].error;
  for (const AircraftSpec& aircraft : plan.cases[1].scenario->aircraft) {
    EXPECT_EQ(aircraft.nominal_speed_mps, 22.0);
  }
  // The base's separation_deg is replaced, not contradicted.
  EXPECT_EQ(plan.cases[1].scenario->policy.separation_rad, 1.0);
}

TEST(SweepSpec, InvalidCasesAreRecordedNotFatal) {
  const SweepPlan plan = plan_sweep(parse(kBase + R"(
[[axis]]
key = "policy.standoff_m"
values = [300, -5, 400]
)"));
  ASSERT_EQ(plan.cases.size(), 3u);
  EXPECT_TRUE(plan.cases[0].scenario);
  EXPECT_FALSE(plan.cases[1].scenario);
  EXPECT_THAT(plan.cases[1].error, HasSubstr("case 1 (policy.standoff_m = -5)"));
  EXPECT_THAT(plan.cases[1].error, HasSubstr("policy.standoff_m = -5"));
  EXPECT_TRUE(plan.cases[2].scenario);
  const CaseResult result = run_case(plan, 1);
  EXPECT_EQ(result.status, CaseStatus::invalid);
  EXPECT_TRUE(std::isnan(result.metrics[0]));
}

TEST(SweepSpec, SpecMistakesAreLocatedAndNamed) {
  EXPECT_THAT(error_of(kBase + "[[axs]]\nkey = \"policy.name\"\nvalues = [\"gvf\"]\n"),
              HasSubstr("sweep.toml:2:1: axs = "));
  EXPECT_THAT(error_of(kBase + "[[axs]]\nkey = \"policy.name\"\nvalues = [\"gvf\"]\n"),
              HasSubstr("did you mean \"axis\""));
  EXPECT_THAT(error_of(kBase + "[[axis]]\nkey = \"policy.separation_deg\"\nlinspace = [0, 90]\n"),
              HasSubstr("sweep.toml:4:12: axis[1].linspace = [0,90]: must be [from, to, n]"));
  EXPECT_THAT(error_of(kBase + "[[axis]]\nkey = \"sensor.sigma_hat\"\nlogspace = [0, 1, 3]\n"),
              HasSubstr("not exponents"));
  EXPECT_THAT(
      error_of(kBase + "metrics = [\"final_eta\"]\n"),
      HasSubstr("metrics[1] = \"final_eta\": unknown metric; did you mean \"final_eta_hat\"?"));
  EXPECT_THAT(error_of(kBase + "metrics = [\"time_to_rho_max_s\"]\n"),
              HasSubstr("needs its threshold in metres"));
  EXPECT_THAT(error_of(kBase + "metrics = [\"montecarlo_anees\"]\n"), HasSubstr("[montecarlo]"));
  EXPECT_THAT(error_of("[[axis]]\nkey = \"policy.name\"\nvalues = [\"gvf\"]\n"),
              HasSubstr("base: required key is missing"));
  // A key the scenario does not have is the spec's mistake (it would make every case invalid).
  EXPECT_THAT(error_of(kBase + "[[axis]]\nkey = \"policy.standof_m\"\nvalues = [300]\n"),
              HasSubstr("axis policy.standof_m"));
  EXPECT_THAT(error_of(kBase + "[[axis]]\nkey = \"aircraft[3].altitude_m\"\nvalues = [0]\n"),
              HasSubstr("the base scenario has 2 aircraft"));
  EXPECT_THAT(error_of(kBase + "[[axis]]\nkey = \"aircraft[0].altitude_m\"\nvalues = [0]\n"),
              HasSubstr("1-based"));
  EXPECT_THAT(error_of(kBase + "[[axis]]\nkey = \"policy.name\"\nvalues = [\"gvf\"]\n"
                               "[[axis]]\nkey = \"policy.name\"\nvalues = [\"rad\"]\n"),
              HasSubstr("each key may be varied by one axis only"));
  // TOML syntax errors keep toml++'s location.
  EXPECT_THAT(error_of(kBase + "[[axis]\n"), HasSubstr("sweep.toml:2:"));
}

// [montecarlo].particles: the particle filter's N, for estimator = "pf" only; recorded in the
// canonical form (what --resume compares) only for the PF, so other specs' forms are unchanged.
TEST(SweepSpec, MonteCarloParticlesForTheParticleFilterOnly) {
  const std::string table = "[montecarlo]\nruns = 10\nseed = 1\n";
  const SweepSpec pf = parse(kBase + table + "estimator = \"pf\"\nparticles = 250\n");
  ASSERT_TRUE(pf.montecarlo);
  EXPECT_EQ(pf.montecarlo->estimator.particles, 250);
  EXPECT_EQ(pf.canonical()["montecarlo"]["particles"], 250);
  const SweepSpec ekf = parse(kBase + table);
  EXPECT_FALSE(ekf.canonical()["montecarlo"].contains("particles"));
  EXPECT_THAT(error_of(kBase + table + "estimator = \"pf\"\nparticles = 0\n"),
              HasSubstr("montecarlo.particles = 0: must be an integer in [1, 10000000]"));
  EXPECT_THAT(error_of(kBase + table + "estimator = \"pf\"\nparticles = 1.5\n"),
              HasSubstr("montecarlo.particles = 1.5: must be an integer in [1, 10000000]"));
  EXPECT_THAT(error_of(kBase + table + "particles = 100\n"),
              HasSubstr("montecarlo.particles = 100: applies to estimator = \"pf\" only"));
}

// The limits (docs/sweeps.md): at most 100 000 values per linspace/logspace axis and 10 000 000
// cases, each axis checked against the product of those before it, before its values are made
// (the fuzz harness's contract: a spec of many long axes once expanded them all before counting
// the cases).
TEST(SweepSpec, HugeSweepsAreRefusedBeforeTheyAreExpanded) {
  const auto axis = [](const std::string& key, const std::string& range) {
    return "[[axis]]\nkey = \"" + key + "\"\n" + range + "\n";
  };
  EXPECT_THAT(
      error_of(kBase + axis("time.step_s", "linspace = [0, 1, 1000000000]")),
      HasSubstr("axis[1].linspace = [0,1,1000000000]: n must be an integer in [1, 100000]"));
  EXPECT_THAT(error_of(kBase + axis("time.step_s", "logspace = [1, 10, 100001]")),
              HasSubstr("n must be an integer in [1, 100000]"));
  // 100 000² = 1e10 cases: refused at the second axis, naming it.
  const std::string wide = "linspace = [0, 1, 100000]";
  const std::string too_wide =
      error_of(kBase + axis("time.step_s", wide) + axis("policy.standoff_m", wide));
  EXPECT_THAT(too_wide, HasSubstr("axis[2].linspace = [0,1,100000]: the sweep would have"));
  EXPECT_THAT(too_wide, HasSubstr("cases; at most 10000000 are allowed"));
  // 1000⁴ = 1e12 cases from short axes: refused at the third (1e9 > 1e7).
  const std::string thousand = "linspace = [0, 1, 1000]";
  EXPECT_THAT(
      error_of(kBase + axis("time.step_s", thousand) + axis("policy.standoff_m", thousand) +
               axis("policy.separation_deg", thousand) + axis("sensor.range_sigma_m", thousand)),
      HasSubstr("axis[3].linspace = [0,1,1000]: the sweep would have"));
  // Explicit values count too: 10⁸ cases from eight arrays of ten, refused at the eighth.
  const char* const keys[] = {"time.step_s",
                              "time.steps",
                              "policy.standoff_m",
                              "policy.separation_deg",
                              "sensor.range_sigma_m",
                              "sensor.bearing_sigma_deg",
                              "aircraft[1].altitude_m",
                              "aircraft[2].altitude_m"};
  std::string arrays = kBase;
  for (const char* key : keys) arrays += axis(key, "values = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]");
  EXPECT_THAT(error_of(arrays), HasSubstr("axis[8].values = [1,2,3,4,5,6,7,8,9,10]: the sweep"));
  // The limits themselves are allowed: 100 000 × 100 = 10 000 000 cases (parsed, not planned).
  const SweepSpec largest = parse(kBase + axis("time.step_s", wide) +
                                  axis("policy.standoff_m", "linspace = [0, 1, 100]"));
  EXPECT_EQ(largest.case_count(), 10'000'000u);
}

// A linspace between ends of opposite sign near the largest double: b − a overflows, the values
// stay finite (a fuzz-contract check: no inf from finite ends). The midpoint of ±1.7e308 is 0
// exactly (0.5·a + 0.5·b with b = −a), the quarter points ∓0.85e308 to rounding.
TEST(SweepSpec, LinspaceOverTheWholeDoubleRangeIsFinite) {
  const SweepSpec spec = parse(kBase +
                               "[[axis]]\nkey = \"policy.standoff_m\"\n"
                               "linspace = [-1.7e308, 1.7e308, 5]\n");
  const std::vector<nlohmann::json>& values = spec.dimensions.at(0).axes.at(0).values;
  ASSERT_EQ(values.size(), 5u);
  EXPECT_EQ(values[0].get<double>(), -1.7e308);
  EXPECT_DOUBLE_EQ(values[1].get<double>(), -0.85e308);
  EXPECT_EQ(values[2].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(values[3].get<double>(), 0.85e308);
  EXPECT_EQ(values[4].get<double>(), 1.7e308);
}

// User text echoed in a message has its control characters escaped, so that the message is one
// line (a fuzz finding: a metric name holding a line break, fuzz/regression/sweep/).
TEST(SweepSpec, MessagesEchoingUserTextStayOneLine) {
  const std::string metric = error_of(kBase + "metrics = [\"max_r\\nge_m\"]\n");
  EXPECT_THAT(metric, HasSubstr("metrics[1] = \"max_r\\nge_m\": unknown metric"));
  EXPECT_EQ(metric.find('\n'), std::string::npos);
  const std::string key =
      error_of(kBase + "[[axis]]\nkey = \"policy.\\u0001name\"\nvalues = [\"gvf\"]\n");
  EXPECT_THAT(key, HasSubstr("axis[1].key = \"policy.\\u0001name\""));
  EXPECT_EQ(key.find('\x01'), std::string::npos);
  // A case's label echoes its value: an invalid policy name with a line break.
  const SweepPlan plan =
      plan_sweep(parse(kBase + "[[axis]]\nkey = \"policy.name\"\nvalues = [\"g\\nvf\"]\n"));
  ASSERT_EQ(plan.cases.size(), 1u);
  EXPECT_THAT(plan.cases[0].error, HasSubstr("case 0 (policy.name = g\\nvf)"));
  EXPECT_EQ(plan.cases[0].error.find('\n'), std::string::npos);
}

TEST(SweepSpec, BaseFileIsRelativeToTheSpecAndRefusedWithoutAFolder) {
  const auto dir = standoff::testing::scratch_directory("sweep-spec-base");
  std::filesystem::create_directories(dir / "specs");
  std::filesystem::copy_file(std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples/fig3_rad.toml",
                             dir / "specs/mine.toml");
  { std::ofstream(dir / "specs/sweep.toml") << "base = \"mine.toml\"\n"; }
  const SweepSpec spec = load_sweep_spec(dir / "specs/sweep.toml");
  EXPECT_EQ(spec.base["policy"]["name"], "rad");
  EXPECT_EQ(spec.case_count(), 1u);
  try {
    parse_sweep_spec("base = \"mine.toml\"\n", "fuzz", std::nullopt);
    ADD_FAILURE() << "a file base without a folder was accepted";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(),
                HasSubstr("fuzz:1:8: base = \"mine.toml\": a base file is not allowed"));
  }
  try {
    parse_sweep_spec("base = \"missing.toml\"\n", "s", dir / "specs");
    ADD_FAILURE() << "a missing base file was accepted";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("does not exist"));
  }
  std::filesystem::remove_all(dir);
}

TEST(SweepSpec, InlineBaseAndCanonicalFormRoundTrip) {
  const std::string text = R"(
metrics = ["final_rho_max_m", "time_to_rho_max_s:2.5"]
[base.time]
step_s = 1
steps = 20
[base.target]
position_m = [0, 0]
velocity_mps = [0, 0]
[[base.aircraft]]
position_m = [300, 0]
heading_rad = 1.5707963267948966
[[base.aircraft]]
position_m = [0, 300]
heading_rad = 3.141592653589793
[base.policy]
name = "gvf"
standoff_m = 300
separation_deg = 90
[base.sensor]
range_sigma_m = "inf"
bearing_sigma_deg = 1
[[axis]]
key = "policy.separation_deg"
values = [60, 90]
)";
  const SweepSpec spec = parse_sweep_spec(text, "inline", std::nullopt);
  const SweepSpec again = parse_sweep_spec_json(spec.canonical(), "canonical", std::nullopt);
  EXPECT_EQ(again.canonical(), spec.canonical());
  const SweepPlan plan = plan_sweep(again);
  ASSERT_TRUE(plan.cases[0].scenario) << plan.cases[0].error;
  EXPECT_TRUE(std::isinf(plan.cases[0].scenario->sensor.range_sigma_m));  // "inf" survives
  EXPECT_EQ(plan.metric_columns,
            (std::vector<std::string>{"final_rho_max_m", "time_to_rho_max_2p5m_s"}));
}

TEST(SweepSpec, EveryExampleSpecPlansWithoutInvalidCases) {
  int specs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(STANDOFF_SOURCE_DIR) / "examples")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("sweep_", 0) != 0 || entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(name);
    ++specs;
    const SweepPlan plan = plan_sweep(load_sweep_spec(entry.path()));
    for (const SweepCase& c : plan.cases) EXPECT_TRUE(c.scenario) << c.error;
  }
  EXPECT_GE(specs, 1);
}

}  // namespace
}  // namespace standoff::studies

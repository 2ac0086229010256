// The particle filter (src/estimation/particle_filter.cpp, docs/estimation.md "Particle
// filter"): its moments against the Kalman filter's in a linear-Gaussian case, velocity
// diversity on the deterministic constant-velocity target, no NaN, determinism, bad input.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "standoff/error.hpp"
#include "standoff/estimation/estimators.hpp"
#include "standoff/estimation/monte_carlo.hpp"
#include "standoff/information/fisher.hpp"
#include "standoff/io/scenario_file.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

Scenario fig3(int steps) {
  Scenario scenario = load_scenario(STANDOFF_SOURCE_DIR "/examples/fig3_gvf.toml");
  scenario.time.steps = steps;
  return scenario;
}

EstimatorSettings pf_settings(long long particles, Initialisation init = Initialisation::prior) {
  EstimatorSettings settings;
  settings.name = "pf";
  settings.particles = particles;
  settings.init = init;
  return settings;
}

// The PF's moments against the exact posterior N(m, P) of a linear-Gaussian problem, with the
// tolerance taken from the PF's own Monte Carlo error. The PF is run M = 20 times on the same
// measurements with independent particle streams (its stream is seeded by a hash of the prior
// draw x̂₀, so each replica moves x̂₀ by 1e-13 relative: the posterior moves by ~1e-15 m, its own
// stream is new). Derivation: a replica's mean error e_r = m_pf,r − m has, over the replicas,
// mean b (the PF's bias, 0 for a consistent filter) and variance s² = m_N P_ii/N, where m_N
// collects the importance weighting (≤ N/ESS ≤ 2) and every resampling + jitter stage since the
// start (each ≤ (1 + h²) P/N in a direction no later measurement corrects). m_N depends on how
// often the filter resampled, so s is measured rather than assumed: the replicas' sample mean ē
// and sample standard deviation ŝ give t = ē √M / ŝ ~ Student t with M − 1 = 19 degrees of
// freedom when b = 0, and |t| ≤ 4.5 fails with probability 2.4·10⁻⁴. The same for the variance
// ratio P_pf,ii/P_ii − 1 (its bias from the weighted sample variance, 1/ESS ≤ 2/N = 5·10⁻⁴, is
// far below the test's resolution ŝ/√M ≈ 0.015). Power: ŝ itself must be below 0.25 σ_i (for the
// mean) and 0.25 (the variance), so a bias of a few hundredths of σ_i would be seen.
TEST(ParticleFilter, MomentsApproachTheKalmanFilterInTheLinearGaussianCase) {
  // The nearly linear Fig. 3 problem of monte_carlo_test.cpp: σ_R = 5 cm, σ_θ = 1e-4 rad (3 cm at
  // 300 m), prior 5 cm / 5 cm/s. The curvature of h over the posterior's spread is ~σ/ρ ≈ 2e-4
  // of the noise, so the posterior is Gaussian to that order and the EKF (an independent
  // implementation: Joseph updates) is its exact Kalman mean and covariance.
  Scenario scenario = fig3(10);
  scenario.sensor.range_sigma_m = 0.05;
  scenario.sensor.bearing_sigma_rad = 1e-4;
  scenario.estimation.prior_position_sigma_m = 0.05;
  scenario.estimation.prior_velocity_sigma_mps = 0.05;
  const Trajectory trajectory = simulate(scenario);
  const EstimationProblem problem = EstimationProblem::from_scenario(scenario, trajectory);
  constexpr int n = 4000, replicas = 20;
  constexpr double t_limit = 4.5;
  EstimatorSettings ekf_settings;
  ekf_settings.name = "ekf";
  for (std::uint64_t run = 0; run < 2; ++run) {
    MeasurementSimulator simulator(problem);
    simulator.reset(7, run);
    const Eigen::Vector4d prior = simulator.draw_initial_estimate();
    std::vector<std::vector<Observation>> record;
    for (int k = 1; k <= problem.epochs; ++k) {
      record.emplace_back();
      simulator.advance(k, record.back());
    }
    auto ekf = make_estimator(problem, ekf_settings);
    ekf->reset(prior);
    std::vector<Estimate> reference;
    for (int k = 1; k <= problem.epochs; ++k) {
      ekf->process(k, record[static_cast<std::size_t>(k - 1)]);
      reference.push_back(ekf->estimate());
    }
    // errors[k][i]: the replicas' normalised mean errors (m_pf − m)/σ and variance ratios − 1.
    std::vector<std::array<std::vector<double>, 8>> errors(
        static_cast<std::size_t>(problem.epochs));
    for (int r = 0; r < replicas; ++r) {
      auto pf = make_estimator(problem, pf_settings(n));
      pf->reset(prior * (1.0 + 1e-13 * r));
      for (int k = 1; k <= problem.epochs; ++k) {
        pf->process(k, record[static_cast<std::size_t>(k - 1)]);
        const Estimate p = pf->estimate(), &e = reference[static_cast<std::size_t>(k - 1)];
        ASSERT_TRUE(p.covariance_valid);
        for (int i = 0; i < 4; ++i) {
          const double sigma = std::sqrt(e.covariance(i, i));
          auto& row = errors[static_cast<std::size_t>(k - 1)];
          row[static_cast<std::size_t>(i)].push_back((p.state(i) - e.state(i)) / sigma);
          row[static_cast<std::size_t>(4 + i)].push_back(p.covariance(i, i) / e.covariance(i, i) -
                                                         1.0);
        }
      }
    }
    for (int k : {1, 3, 10}) {
      for (std::size_t q = 0; q < 8; ++q) {
        const std::vector<double>& x = errors[static_cast<std::size_t>(k - 1)][q];
        double mean = 0.0;
        for (double v : x) mean += v / replicas;
        double squares = 0.0;
        for (double v : x) squares += (v - mean) * (v - mean);
        const double sd = std::sqrt(squares / (replicas - 1));
        const char* what = q < 4 ? "mean" : "variance";
        EXPECT_LT(std::abs(mean) * std::sqrt(replicas), t_limit * sd)
            << what << " run " << run << " k = " << k << " i = " << q % 4 << ": " << mean << " ± "
            << sd;
        EXPECT_LT(sd, 0.25) << what << " run " << run << " k = " << k << " i = " << q % 4;
      }
    }
  }
}

// The earlier attempt's defects on the deterministic constant-velocity target (no process
// noise): the velocity error frozen after the first resampling, NaN in some runs. Here, the
// paper's set-up with its 1000 m / 100 m/s prior, 50 runs of 150 epochs: every estimate and
// covariance finite, the velocity spread positive at every epoch, the velocity estimate still
// moving between k = 50 and 150 in every run, and the velocity RMSE falling with the bound.
TEST(ParticleFilter, KeepsVelocityDiversityWithoutProcessNoise) {
  const Scenario scenario = fig3(150);
  const Trajectory trajectory = simulate(scenario);
  const EstimationProblem problem = EstimationProblem::from_scenario(scenario, trajectory);
  const std::vector<Eigen::MatrixXd> information = fisher_information(
      trajectory.sensing_geometry(), scenario.sensor, scenario.information_options());
  const auto velocity_bound = [&](int k) {
    const Eigen::Matrix4d bound = information[static_cast<std::size_t>(k - 1)].inverse();
    return std::sqrt(bound(2, 2) + bound(3, 3));
  };
  constexpr int runs = 50;
  std::vector<double> squared(151, 0.0);
  auto pf = make_estimator(problem, pf_settings(1000));
  MeasurementSimulator simulator(problem);
  std::vector<Observation> observations;
  for (int run = 0; run < runs; ++run) {
    simulator.reset(11, static_cast<std::uint64_t>(run));
    pf->reset(simulator.draw_initial_estimate());
    Eigen::Vector2d velocity_k50 = Eigen::Vector2d::Zero();
    for (int k = 1; k <= problem.epochs; ++k) {
      simulator.advance(k, observations);
      pf->process(k, observations);
      const Estimate e = pf->estimate();
      ASSERT_TRUE(e.state.allFinite()) << "run " << run << " k = " << k;
      ASSERT_TRUE(e.covariance.allFinite()) << "run " << run << " k = " << k;
      ASSERT_TRUE(e.covariance_valid) << "run " << run << " k = " << k;
      const double spread = std::sqrt(e.covariance(2, 2) + e.covariance(3, 3));
      // Not collapsed: a cloud of copies of one particle has spread 0. A tenth of the bound is
      // far below what a consistent cloud shows (the ANEES check of the study says ≈ 1).
      ASSERT_GT(spread, 0.1 * velocity_bound(k)) << "run " << run << " k = " << k;
      squared[static_cast<std::size_t>(k)] +=
          (e.state.tail<2>() - simulator.truth().tail<2>()).squaredNorm();
      if (k == 50) velocity_k50 = e.state.tail<2>();
    }
    EXPECT_NE(pf->estimate().state.tail<2>(), velocity_k50) << "run " << run;
  }
  const auto rmse = [&](int k) { return std::sqrt(squared[static_cast<std::size_t>(k)] / runs); };
  // The bound falls by a factor ~3 from k = 20 to 150; the RMSE must follow it.
  EXPECT_LT(rmse(50), rmse(20));
  EXPECT_LT(rmse(150), rmse(50));
  EXPECT_LT(rmse(150), 0.5 * rmse(20));
  // 50 runs: se(RMSE)/RMSE ≈ 1/(2√50) = 0.07 for a 2-D Gaussian error; 1.5 is 7 se above 1.
  EXPECT_LT(rmse(150) / velocity_bound(150), 1.5);
  EXPECT_LT(rmse(20) / velocity_bound(20), 1.5);
}

TEST(ParticleFilter, DeterministicForAFixedSeedAndThreadCount) {
  Scenario scenario = fig3(30);
  MonteCarloOptions options;
  options.runs = 8;
  options.seed = 3;
  options.estimator = pf_settings(300);
  options.threads = 1;
  const MonteCarloResult one = run_monte_carlo(scenario, options);
  const MonteCarloResult again = run_monte_carlo(scenario, options);
  options.threads = 2;
  const MonteCarloResult two = run_monte_carlo(scenario, options);
  for (Eigen::Index j = 0; j < one.epoch.size(); ++j) {
    EXPECT_EQ(one.rmse_position_m(j), again.rmse_position_m(j));
    EXPECT_EQ(one.rmse_position_m(j), two.rmse_position_m(j));
    EXPECT_EQ(one.rmse_velocity_mps(j), two.rmse_velocity_mps(j));
    EXPECT_EQ(one.anees(j), two.anees(j));
  }
  // The seed matters: another seed, other draws.
  options.seed = 4;
  const MonteCarloResult other = run_monte_carlo(scenario, options);
  EXPECT_NE(one.rmse_position_m(one.epoch.size() - 1),
            other.rmse_position_m(other.epoch.size() - 1));
}

TEST(ParticleFilter, RunsWithProcessNoiseAndTheMeasurementInitialisation) {
  Scenario noisy = load_scenario(STANDOFF_SOURCE_DIR "/examples/process_noise_gvf.toml");
  noisy.time.steps = 20;
  MonteCarloOptions options;
  options.runs = 4;
  options.seed = 1;
  options.estimator = pf_settings(200, Initialisation::measurements);
  const MonteCarloResult r = run_monte_carlo(noisy, options);
  EXPECT_TRUE(r.rmse_position_m.allFinite());
  // A static target without a prior: the first fix starts the cloud.
  Scenario still = fig3(10);
  still.estimation.target_model = TargetModel::static_position;
  still.estimation.prior_position_sigma_m.reset();
  still.estimation.prior_velocity_sigma_mps.reset();
  still.target.velocity_mps = Eigen::Vector2d::Zero();
  options.estimator = pf_settings(200, Initialisation::prior);
  const MonteCarloResult s = run_monte_carlo(still, options);
  EXPECT_TRUE(s.rmse_position_m.allFinite());
  EXPECT_LT(s.rmse_position_m(s.epoch.size() - 1), 3.0 * s.crlb_position_m(s.epoch.size() - 1));
}

TEST(ParticleFilter, RefusesABadParticleCount) {
  const Scenario scenario = fig3(5);
  const Trajectory trajectory = simulate(scenario);
  const EstimationProblem problem = EstimationProblem::from_scenario(scenario, trajectory);
  const std::string allowed =
      ": must be an integer in [1, 10000000] (each particle costs 88 bytes per worker thread: "
      "0.88 GB at the cap)";
  for (long long bad : {0LL, -3LL, kMaxParticles + 1, 1'000'000'000'000LL}) {
    try {
      make_estimator(problem, pf_settings(bad));
      ADD_FAILURE() << "no throw for " << bad;
    } catch (const InputError& error) {
      EXPECT_EQ(std::string(error.what()), "particles = " + std::to_string(bad) + allowed);
    }
  }
  try {
    check_particle_count(0, "--particles");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), "--particles = 0" + allowed);
  }
  EXPECT_NO_THROW(check_particle_count(1));
  EXPECT_NO_THROW(check_particle_count(kMaxParticles));
  EXPECT_NO_THROW(make_estimator(problem, pf_settings(1)));  // one particle: legal, poor
}

}  // namespace
}  // namespace standoff

// The optimum (optimal/optimum.hpp): the criterion against the library's own Fisher recursion,
// its analytic gradient and the constraint Jacobian against central finite differences, the
// forward pass against the simulation, and (with NLopt) the optimisation: no worse than its
// starts, the standoff kept at every epoch, the closed-form optimum of Sec. III, bad input and
// non-convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "standoff/analysis/sensitivity.hpp"
#include "standoff/error.hpp"
#include "standoff/information/criteria.hpp"
#include "standoff/information/fisher.hpp"
#include "standoff/optimal/optimum.hpp"
#include "standoff/simulation.hpp"

namespace standoff {
namespace {

constexpr double kPi = std::numbers::pi;

// Two aircraft on the 300 m circle at θ = 0 and 90° with the field's headings (on_orbit_start).
Scenario pair_scenario(int steps, TargetModel model, Eigen::Vector2d target_velocity_mps) {
  Scenario scenario;
  scenario.time.steps = steps;
  scenario.target.velocity_mps = target_velocity_mps;
  scenario.estimation.target_model = model;
  scenario.aircraft.resize(2);
  for (int i = 0; i < 2; ++i) {
    const AircraftState start = scenario.on_orbit_start(scenario.aircraft[i], i * kPi / 2.0);
    scenario.aircraft[i].position_m = start.position_m;
    scenario.aircraft[i].heading_rad = start.heading_rad;
  }
  return scenario;
}

// A scenario that exercises every position channel: altitude, elevation, range-dependent range
// noise, P_d < 1, a max range well beyond the orbit, the moving target with its prior, wind.
Scenario rich_scenario() {
  Scenario scenario = pair_scenario(60, TargetModel::constant_velocity, {6.0, 2.0});
  scenario.wind_velocity_mps = {1.0, -3.0};
  scenario.aircraft[0].altitude_m = 120.0;
  scenario.aircraft[1].altitude_m = 80.0;
  scenario.sensor.elevation_sigma_rad = 0.02;
  scenario.sensor.limits.range_sigma_exponent = 1.0;
  scenario.sensor.limits.range_sigma_reference_m = 300.0;
  scenario.sensor.limits.detection_probability = 0.8;
  scenario.sensor.limits.max_range_m = 5000.0;
  return scenario;
}

Eigen::VectorXd random_controls(const OptimumProblem& problem, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> uniform(-0.9, 0.9);
  Eigen::VectorXd controls(problem.variables());
  for (Eigen::Index j = 0; j < controls.size(); ++j) controls(j) = uniform(generator);
  return controls;
}

TEST(OptimumProblem, CriterionEqualsTheLibrarysFisherRecursionOnTheSameTrajectory) {
  // score() runs its own recursion with the information formulas written in d = p_a − p_t; the
  // library's fisher recursion over the stored trajectory is the independent reference.
  for (const OptimumCriterion criterion :
       {OptimumCriterion::log_det, OptimumCriterion::a_position, OptimumCriterion::rho_max}) {
    OptimumOptions options;
    options.criterion = criterion;
    options.block_steps = 7;  // a last knot beyond K − 1 (59 = 8·7 + 3)
    const OptimumProblem problem(rich_scenario(), options);
    const Eigen::VectorXd controls = random_controls(problem, 3);
    const double reference =
        optimum_criterion_value(criterion, problem.final_information(controls));
    // 1e-10 relative: two summation orders of the same 60 epochs and a Cholesky against the
    // library's pivoted factorisation differ by a few ulps per step.
    EXPECT_NEAR(problem.criterion_value(controls), reference, 1e-10 * std::abs(reference))
        << optimum_criterion_name(criterion);
  }
}

// Central differences of the score in the scaled controls.
Eigen::VectorXd finite_difference_gradient(const OptimumProblem& problem,
                                           const Eigen::VectorXd& controls, double h) {
  Eigen::VectorXd gradient(controls.size());
  for (Eigen::Index j = 0; j < controls.size(); ++j) {
    Eigen::VectorXd plus = controls, minus = controls;
    plus(j) += h;
    minus(j) -= h;
    gradient(j) = (problem.score(plus) - problem.score(minus)) / (2.0 * h);
  }
  return gradient;
}

TEST(OptimumProblem, GradientMatchesCentralDifferencesForEveryCriterion) {
  // Tolerance 1e-6 relative (in the norm): with h = 1e-5 in controls scaled to [−1, 1] the central
  // difference's truncation error is ~h² |s'''| ≈ 1e-10 of the gradient, and its round-off
  // ~ε |s| / h ≈ 1e-16 · 40 / 1e-5 = 4e-10 absolute against gradient norms of 0.1 to 10. A
  // wrong term of the chain (a missing sensitivity row, the adjoint's transpose, a sign) is
  // O(1) relative.
  for (const OptimumCriterion criterion :
       {OptimumCriterion::log_det, OptimumCriterion::a_position, OptimumCriterion::rho_max}) {
    for (const TargetModel model : {TargetModel::static_position, TargetModel::constant_velocity}) {
      Scenario scenario = rich_scenario();
      scenario.estimation.target_model = model;
      if (model == TargetModel::static_position) scenario.target.velocity_mps.setZero();
      OptimumOptions options;
      options.criterion = criterion;
      options.block_steps = 10;
      const OptimumProblem problem(scenario, options);
      const Eigen::VectorXd controls = random_controls(problem, 11);
      Eigen::VectorXd analytic;
      problem.score(controls, &analytic);
      const Eigen::VectorXd numeric = finite_difference_gradient(problem, controls, 1e-5);
      EXPECT_LT((analytic - numeric).norm(), 1e-6 * numeric.norm())
          << optimum_criterion_name(criterion) << " model " << static_cast<int>(model)
          << "\nanalytic " << analytic.head(6).transpose() << "\nnumeric  "
          << numeric.head(6).transpose();
    }
  }
}

TEST(OptimumProblem, ConstraintJacobianMatchesCentralDifferences) {
  const OptimumProblem problem(rich_scenario(), OptimumOptions{});
  const Eigen::VectorXd controls = random_controls(problem, 5);
  Eigen::MatrixXd jacobian;
  problem.constraint_values(controls, &jacobian);
  const double h = 1e-6;
  Eigen::MatrixXd numeric(problem.constraints(), problem.variables());
  for (int j = 0; j < problem.variables(); ++j) {
    Eigen::VectorXd plus = controls, minus = controls;
    plus(j) += h;
    minus(j) -= h;
    numeric.col(j) =
        (problem.constraint_values(plus) - problem.constraint_values(minus)) / (2.0 * h);
  }
  // The constraints are 1 − r/r_min, of order 1: entries accurate to ~1e-9 absolute.
  EXPECT_LT((jacobian - numeric).cwiseAbs().maxCoeff(), 1e-7);
  // Aircraft 1's epochs do not depend on aircraft 2's controls, and epochs 1..L not on the knots
  // after the second (step k uses knots floor(k/L) and floor(k/L) + 1).
  EXPECT_EQ(jacobian.block(0, 2 * problem.blocks(), problem.steps(), 2 * problem.blocks())
                .cwiseAbs()
                .maxCoeff(),
            0.0);
  EXPECT_EQ(jacobian.block(0, 4, 10, 2 * problem.blocks() - 4).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(jacobian.block(0, 2, 10, 2).cwiseAbs().maxCoeff(), 0.0);
}

TEST(OptimumProblem, AggregatedConstraintsBoundTheLargestOfTheirEpochsAndHaveTheirJacobian) {
  OptimumOptions options;
  options.block_steps = 7;  // 60 epochs: 8 intervals of 7 and one of 4
  const OptimumProblem problem(rich_scenario(), options);
  const Eigen::VectorXd controls = random_controls(problem, 8);
  const Eigen::VectorXd full = problem.constraint_values(controls);
  Eigen::MatrixXd jacobian;
  const Eigen::VectorXd aggregated = problem.aggregated_constraint_values(controls, &jacobian);
  ASSERT_EQ(aggregated.size(), 2 * 9);
  for (int i = 0; i < 2; ++i) {
    for (int b = 0; b < 9; ++b) {
      const int count = std::min(7, 60 - 7 * b);
      const double largest = full.segment(i * 60 + 7 * b, count).maxCoeff();
      EXPECT_GE(aggregated(i * 9 + b), largest);
      EXPECT_LE(aggregated(i * 9 + b),
                largest + std::log(count) / OptimumProblem::kAggregationSharpness + 1e-15);
    }
  }
  Eigen::MatrixXd numeric(aggregated.size(), problem.variables());
  const double h = 1e-7;
  for (int j = 0; j < problem.variables(); ++j) {
    Eigen::VectorXd plus = controls, minus = controls;
    plus(j) += h;
    minus(j) -= h;
    numeric.col(j) = (problem.aggregated_constraint_values(plus) -
                      problem.aggregated_constraint_values(minus)) / (2.0 * h);
  }
  // ρ = 1e4 makes the aggregate's curvature ~ρ |∇c|² ≈ 1e4 · 1e-2: central differences with
  // h = 1e-7 are accurate to ~1e-8 absolute.
  EXPECT_LT((jacobian - numeric).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(OptimumProblem, OneStepBlocksReplayAPolicysRunExactly) {
  // With blocks of one step the controls are the policy's own command sequence (gvf saturates
  // its commands, so nothing is clipped), and the forward pass is the simulation's unicycle.
  Scenario scenario = pair_scenario(450, TargetModel::constant_velocity, {10.0, 0.0});
  const Trajectory flown = simulate(scenario);
  OptimumOptions options;
  options.block_steps = 1;
  const OptimumProblem problem(scenario, options);
  const Eigen::VectorXd controls = problem.controls_from(flown);
  const Trajectory replay = problem.trajectory(controls);
  EXPECT_LT((replay.x_m - flown.x_m).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((replay.y_m - flown.y_m).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((replay.range_m - flown.range_m).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((problem.controls_from(replay) - controls).cwiseAbs().maxCoeff(), 1e-15);
  // violation_m() is the distance inside the standoff: gvf dips below 300 m by its ripple.
  const double closest = flown.range_m.bottomRows(450).minCoeff();
  EXPECT_NEAR(problem.violation_m(controls), std::max(0.0, 300.0 - closest), 1e-9);
}

TEST(OptimumProblem, RefusesWhatItDoesNotModelAndBadOptions) {
  Scenario scenario = pair_scenario(20, TargetModel::constant_velocity, {10.0, 0.0});
  OptimumOptions options;
  options.block_steps = 0;
  EXPECT_THROW(OptimumProblem(scenario, options), InputError);
  EXPECT_THROW(parse_optimum_criterion("logdet", "--criterion"), InputError);
  EXPECT_EQ(parse_optimum_criterion("rho_max", "--criterion"), OptimumCriterion::rho_max);
  Scenario doppler = scenario;
  doppler.sensor.range_rate_sigma_mps = 0.5;
  EXPECT_THROW(OptimumProblem(doppler, OptimumOptions{}), NotYetError);
  Scenario noisy = scenario;
  noisy.estimation.process_noise_acceleration_sigma_mps2 = 0.1;
  EXPECT_THROW(OptimumProblem(noisy, OptimumOptions{}), NotYetError);
  const OptimumProblem problem(scenario, OptimumOptions{});
  EXPECT_THROW(problem.score(Eigen::VectorXd::Zero(3)), InputError);
}

TEST(Optimize, WithoutNloptSaysSo) {
  if (optimizer_available()) {
    GTEST_SKIP() << "built with NLopt";
  }
  EXPECT_THROW(optimize_trajectories(pair_scenario(20, TargetModel::constant_velocity, {10, 0})),
               NotYetError);
}

TEST(Optimize, NoWorseThanAnyStartAndKeepsTheStandoffAtEveryEpoch) {
  if (!optimizer_available()) {
    GTEST_SKIP() << "built without NLopt";
  }
  Scenario scenario = pair_scenario(150, TargetModel::constant_velocity, {10.0, 0.0});
  OptimumOptions options;
  options.start_policies = {"gvf", "gvf_rad", "rad"};
  const OptimumResult result = optimize_trajectories(scenario, options);
  ASSERT_EQ(result.starts.size(), 3u);
  for (const OptimumStart& start : result.starts) {
    ASSERT_TRUE(start.simulated) << start.name << ": " << start.note;
    // Every start's own end point, and the start itself when it was feasible.
    if (start.found_feasible) {
      EXPECT_GE(result.criterion_value, start.final_criterion);
    }
    if (start.start_violation_m <= options.constraint_tolerance_m) {
      EXPECT_GE(result.criterion_value, start.start_criterion) << start.name;
    }
    // The flyable policies' own runs: the optimum is an upper bound for what they achieve
    // within the standoff, up to what their dip inside it buys (gvf's ripple: < 1 m).
    if (!start.places_aircraft) {
      EXPECT_GE(result.criterion_value, start.policy_criterion) << start.name;
    }
  }
  EXPECT_LE(result.max_violation_m, options.constraint_tolerance_m);
  const double closest = result.trajectory.range_m.bottomRows(150).minCoeff();
  EXPECT_GE(closest, scenario.policy.standoff_m - options.constraint_tolerance_m);
  // The trajectory keeps the limits: its commands are the block controls.
  EXPECT_LE(result.trajectory.speed_mps.maxCoeff(), 25.0);
  EXPECT_GE(result.trajectory.speed_mps.minCoeff(), 15.0);
  EXPECT_LE(result.trajectory.turn_rate_radps.cwiseAbs().maxCoeff(), 0.2);
  // The criterion reported is the library's criterion of the trajectory written.
  const double reference = log_determinant(final_fisher_information(
      result.trajectory.sensing_geometry(), scenario.sensor, scenario.information_options()));
  EXPECT_NEAR(result.criterion_value, reference, 1e-9 * std::abs(reference));
  EXPECT_LT(result.gradient_relative_error, 1e-4);
}

TEST(Optimize, StaticTargetBearingPairReachesTheClosedFormOptimum) {
  // Sec. III: two bearing sensors about a static target gain at most η_D* = (1/(r_min² σ_θ²))²
  // per epoch, at r = r_min and γ = 90° (Eqs. 21–27); over K epochs det J_K <= K² η_D* (Eq. 33:
  // the trace of each epoch's information is at most 2/(r_min² σ_θ²) outside the standoff, and
  // det J <= (trace J / 2)², with equality only for J isotropic). On a wide circle (3000 m) over
  // 60 s each aircraft sweeps at most 0.5 rad, so its own directions cannot make J isotropic:
  // equality needs Σ_k e^{2iθ₁} + e^{2iθ₂} = 0, i.e. γ = 90° (for a common angular rate). The
  // start is gvf keeping γ_des = 45° (its phase law pulls it away from 90°); the optimum must
  // reach the bound with γ at 90° and r at r_min (to the tolerances below).
  if (!optimizer_available()) {
    GTEST_SKIP() << "built without NLopt";
  }
  Scenario scenario;
  scenario.time.steps = 60;
  scenario.target.velocity_mps.setZero();
  scenario.estimation.target_model = TargetModel::static_position;
  scenario.policy.standoff_m = 3000.0;
  scenario.policy.separation_rad = kPi / 4.0;
  scenario.sensor.range_sigma_m = std::numeric_limits<double>::infinity();
  scenario.aircraft.resize(2);
  for (int i = 0; i < 2; ++i) {
    const AircraftState start = scenario.on_orbit_start(scenario.aircraft[i], i * kPi / 2.0);
    scenario.aircraft[i].position_m = start.position_m;
    scenario.aircraft[i].heading_rad = start.heading_rad;
  }
  OptimumOptions options;
  options.start_policies = {"gvf"};
  // Tighter than the default 1e-8: at 1e-8 SLSQP stops with the orbits up to 5 m outside
  // (1.7e-3 below in log det); the test is of where the optimiser goes, not of when it stops.
  options.relative_tolerance = 1e-10;
  const OptimumResult result = optimize_trajectories(scenario, options);
  const double closed_form = std::log(60.0 * 60.0 * eta_d_star(3000.0, scenario.sensor));
  SCOPED_TRACE(::testing::Message() << "start " << result.starts[0].start_criterion
                                    << ", bound " << closed_form);
  // 2.5e-3 in log det (η̂ >= 0.9975): the aggregated constraint may keep an orbit up to
  // log(10)/1e4 of r_min outside it (2.3e-4 relative), which costs up to 2 · 2 · 2.3e-4 = 9.2e-4
  // in log det of bearing information; the rest is where SLSQP stops (at ftol 1e-9 it stopped
  // 1.7e-3 below the bound, η̂ = 0.9983, with the orbits up to 3 m outside, from a start 1.0e-2
  // below). A mean γ of 80° would cost log(sin² 80°) = −0.03.
  EXPECT_NEAR(result.criterion_value, closed_form, 2.5e-3);
  EXPECT_LE(result.criterion_value, closed_form + 1e-5);  // the bound holds outside r_min − 1 mm
  const Trajectory& flown = result.trajectory;
  EXPECT_NEAR(flown.gamma_rad.tail(60).cwiseAbs().mean(), kPi / 2.0, 0.01);
  for (int k = 1; k <= 60; ++k) {
    EXPECT_NEAR(flown.range_m(k, 0), 3000.0, 5.0) << "k = " << k;
    EXPECT_NEAR(flown.range_m(k, 1), 3000.0, 5.0) << "k = " << k;
  }
}

TEST(Optimize, StopsWithTheOptimisersReasonWhenItDoesNotConverge) {
  if (!optimizer_available()) {
    GTEST_SKIP() << "built without NLopt";
  }
  Scenario scenario = pair_scenario(100, TargetModel::constant_velocity, {10.0, 0.0});
  OptimumOptions options;
  options.start_policies = {"gvf_rad"};  // flies outside the standoff: a feasible start
  options.max_evaluations = 2;
  try {
    optimize_trajectories(scenario, options);
    FAIL() << "no NotConvergedError";
  } catch (const NotConvergedError& error) {
    EXPECT_NE(std::string(error.what()).find("MAXEVAL_REACHED"), std::string::npos)
        << error.what();
  }
  options.max_evaluations = 100;
  options.algorithm = "bfgs";
  EXPECT_THROW(optimize_trajectories(scenario, options), InputError);
  options.algorithm = "slsqp";
  options.start_policies = {"nosuch"};
  EXPECT_THROW(optimize_trajectories(scenario, options), InputError);
}

}  // namespace
}  // namespace standoff

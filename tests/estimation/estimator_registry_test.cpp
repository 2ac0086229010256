// The estimator registry (estimators.hpp, src/estimation/estimator_registry.cpp): the registered
// estimators by name, what each supports and records, and the names in messages.
#include <gtest/gtest.h>

#include <string>

#include "standoff/error.hpp"
#include "standoff/estimation/estimators.hpp"

namespace standoff {
namespace {

TEST(EstimatorRegistry, ListsTheEstimatorsByName) {
  const auto definitions = estimator_definitions();
  ASSERT_EQ(definitions.size(), 6u);
  const char* const names[] = {"ekf", "ukf", "mle", "pf", "ekf_augmented", "ekf_schmidt"};
  for (std::size_t i = 0; i < definitions.size(); ++i) {
    EXPECT_EQ(definitions[i]->name, names[i]);
    EXPECT_EQ(&estimator_definition(names[i]), definitions[i]);
    EXPECT_FALSE(definitions[i]->description.empty());
    EXPECT_TRUE(definitions[i]->make);
    EXPECT_TRUE(definitions[i]->record);
  }
  EXPECT_FALSE(estimator_definition("mle").supports_process_noise);
  EXPECT_TRUE(estimator_definition("ekf").supports_process_noise);
  EXPECT_EQ(estimator_names_text(), "ekf, ukf, mle, pf, ekf_augmented or ekf_schmidt");
  EXPECT_EQ(estimator_names_text(true), "ekf, ukf, pf, ekf_augmented or ekf_schmidt");
  EXPECT_FALSE(estimator_definition("ekf").estimates_nuisance);
  EXPECT_TRUE(estimator_definition("ekf_augmented").estimates_nuisance);
  EXPECT_TRUE(estimator_definition("ekf_schmidt").estimates_nuisance);
  EXPECT_TRUE(estimator_definition("pf").supports_process_noise);
  // What run.json records of each (monte_carlo's CLI merges it into run.json's "estimator").
  EXPECT_TRUE(estimator_definition("ekf").record({}, true).contains("form"));
  EXPECT_TRUE(estimator_definition("ukf").record({}, true).contains("sigma_points"));
  const nlohmann::json mle = estimator_definition("mle").record({}, false);
  EXPECT_EQ(mle["prior_term"], false);
  EXPECT_EQ(mle["max_iterations"], 50);
  EstimatorSettings particles;
  particles.particles = 250;
  EXPECT_EQ(estimator_definition("pf").record(particles, true)["particles"], 250);
  try {
    estimator_definition("kalman", "--estimator");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "--estimator = kalman: must be ekf, ukf, mle, pf, ekf_augmented or ekf_schmidt");
  }
}

}  // namespace
}  // namespace standoff

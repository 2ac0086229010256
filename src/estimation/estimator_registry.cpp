// The estimator registry (estimators.hpp). The built-in estimators are listed here, one line
// each; an estimator's definition lives in its own source file.
#include <memory>
#include <vector>

#include "standoff/estimation/estimators.hpp"

namespace standoff {

// Each built-in estimator's source file defines one of these.
EstimatorDefinition ekf_estimator_definition();            // filters.cpp
EstimatorDefinition ukf_estimator_definition();            // filters.cpp
EstimatorDefinition mle_estimator_definition();            // mle.cpp
EstimatorDefinition pf_estimator_definition();             // particle_filter.cpp
EstimatorDefinition ekf_augmented_estimator_definition();  // augmented_filters.cpp
EstimatorDefinition ekf_schmidt_estimator_definition();    // augmented_filters.cpp

namespace {

// The registered definitions, in the order of --help and estimator_names_text(). Built once,
// never changed: the pointers handed out stay valid.
struct Registry {
  std::vector<std::unique_ptr<const EstimatorDefinition>> definitions;
  std::vector<const EstimatorDefinition*> pointers;
  Registry() {
    for (EstimatorDefinition (*make)() :
         {ekf_estimator_definition, ukf_estimator_definition, mle_estimator_definition,
          pf_estimator_definition, ekf_augmented_estimator_definition,
          ekf_schmidt_estimator_definition}) {
      definitions.push_back(std::make_unique<const EstimatorDefinition>(make()));
      pointers.push_back(definitions.back().get());
    }
  }
};

const Registry& registry() {
  static const Registry instance;
  return instance;
}

}  // namespace

std::span<const EstimatorDefinition* const> estimator_definitions() { return registry().pointers; }

}  // namespace standoff

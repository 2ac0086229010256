#pragma once
// The scenario of the paper's Fig. 3 / Table 1 (Sec. II), for the tests: the paper module's one
// definition (paper::fig3_scenario), under the policy named.
#include <string>

#include "standoff/paper/artifacts.hpp"

namespace standoff::testing {

inline Scenario fig3_scenario(const std::string& policy_name) {
  return paper::fig3_scenario(policy_name);
}

}  // namespace standoff::testing

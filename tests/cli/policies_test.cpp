// `standoff policies`: the registry's policies and keys, as a user reads them.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "run_cli.hpp"
#include "standoff/policies/registry.hpp"

namespace standoff {
namespace {

using ::testing::HasSubstr;

TEST(PoliciesCli, ListsEveryPolicyWithItsKeysAndDefaults) {
  const testing::CliResult result = testing::run_cli("policies");
  ASSERT_EQ(result.status, 0) << result.output;
  for (const std::string& name : available_policies()) {
    EXPECT_THAT(result.output, HasSubstr(name + "\n"));
    for (const PolicyKey& key : find_policy(name).keys) {
      EXPECT_THAT(result.output, HasSubstr("    " + key.name + " = ")) << name;
    }
  }
  EXPECT_THAT(result.output, HasSubstr("phase_gain = 0.01275"));
  EXPECT_THAT(result.output, HasSubstr("flyable: no"));
}

TEST(PoliciesCli, UnknownNameExitsTwoWithASuggestion) {
  const testing::CliResult result = testing::run_cli("policies gvf-rad");
  EXPECT_EQ(result.status, 2);
  EXPECT_THAT(result.output, HasSubstr("did you mean \"gvf_rad\"?"));
}

}  // namespace
}  // namespace standoff

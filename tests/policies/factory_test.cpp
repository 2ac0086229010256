// make_policy(): selection by name, unknown names, parameter domains, team sizes.
#include <gtest/gtest.h>

#include <string>
#include <type_traits>

#include "standoff/error.hpp"
#include "standoff/policies/policy.hpp"

namespace standoff {
namespace {

TEST(MakePolicy, KnowsEveryName) {
  for (std::string_view name : available_policies()) {
    PolicyParameters parameters;
    parameters.name = std::string(name);
    const std::unique_ptr<Policy> policy = make_policy(parameters);
    ASSERT_NE(policy, nullptr);
    EXPECT_EQ(policy->name(), name);
  }
  EXPECT_EQ(available_policies().size(), 4u);
}

TEST(MakePolicy, UnknownNameNamesFieldValueAndChoices) {
  PolicyParameters parameters;
  parameters.name = "gfv";
  try {
    make_policy(parameters);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), "policy.name = \"gfv\": one of gvf, rad, gvf_rad, ideal");
  }
}

TEST(MakePolicy, RejectsParametersOutsideTheirDomain) {
  PolicyParameters parameters;
  parameters.standoff_m = -1.0;
  EXPECT_THROW(make_policy(parameters), InputError);
  parameters = {};
  parameters.phase_gain = std::nan("");
  EXPECT_THROW(make_policy(parameters), InputError);
}

TEST(MakePolicy, TeamSizes) {
  // rad and gvf_rad are defined for two aircraft (Eqs. 10–12); gvf and ideal for N ≥ 1.
  for (const char* name : {"rad", "gvf_rad"}) {
    PolicyParameters parameters;
    parameters.name = name;
    const auto policy = make_policy(parameters);
    EXPECT_NO_THROW(policy->check_team_size(2));
    for (int count : {1, 3}) {
      try {
        policy->check_team_size(count);
        FAIL() << name << " accepted " << count << " aircraft";
      } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("exactly 2 aircraft"), std::string::npos)
            << error.what();
      }
    }
  }
  for (const char* name : {"gvf", "ideal"}) {
    PolicyParameters parameters;
    parameters.name = name;
    const auto policy = make_policy(parameters);
    for (int count : {1, 2, 5}) EXPECT_NO_THROW(policy->check_team_size(count));
    EXPECT_THROW(policy->check_team_size(0), InputError);
  }
}

TEST(Policy, IsNotCopyable) {
  static_assert(!std::is_copy_constructible_v<Policy>);
  static_assert(!std::is_copy_assignable_v<Policy>);
  static_assert(std::has_virtual_destructor_v<Policy>);
}

}  // namespace
}  // namespace standoff

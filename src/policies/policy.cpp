#include "standoff/policies/policy.hpp"

#include <array>
#include <cmath>
#include <string>

#include "standoff/error.hpp"
#include "standoff/policies/gvf.hpp"
#include "standoff/policies/gvf_rad.hpp"
#include "standoff/policies/ideal.hpp"
#include "standoff/policies/rad.hpp"

namespace standoff {
namespace {

constexpr std::array<std::string_view, 4> names = {"gvf", "rad", "gvf_rad", "ideal"};

void check_parameters(const PolicyParameters& parameters) {
  if (!(std::isfinite(parameters.standoff_m) && parameters.standoff_m > 0.0)) {
    throw InputError("policy.standoff_m", format_value(parameters.standoff_m),
                     "must be finite and > 0");
  }
  if (!std::isfinite(parameters.separation_rad)) {
    throw InputError("policy.separation_rad", format_value(parameters.separation_rad),
                     "must be finite");
  }
  if (!(std::isfinite(parameters.heading_gain_per_s) && parameters.heading_gain_per_s > 0.0)) {
    throw InputError("policy.heading_gain_per_s", format_value(parameters.heading_gain_per_s),
                     "must be finite and > 0");
  }
  if (!(std::isfinite(parameters.phase_gain) && parameters.phase_gain >= 0.0)) {
    throw InputError("policy.phase_gain", format_value(parameters.phase_gain),
                     "must be finite and >= 0");
  }
}

}  // namespace

void Policy::place(const PolicyStep& /*step*/, std::span<AircraftState> /*states*/,
                   std::span<bool> /*placed*/) {}

std::unique_ptr<Policy> make_policy(const PolicyParameters& parameters) {
  check_parameters(parameters);
  const std::string_view name = parameters.name;
  if (name == "gvf") return std::make_unique<GvfPolicy>(parameters);
  if (name == "rad") return std::make_unique<RadPolicy>(parameters);
  if (name == "gvf_rad") return std::make_unique<GvfRadPolicy>(parameters);
  if (name == "ideal") return std::make_unique<IdealPolicy>(parameters);
  throw InputError("policy.name", "\"" + parameters.name + "\"", "one of gvf, rad, gvf_rad, ideal");
}

std::span<const std::string_view> available_policies() { return names; }

}  // namespace standoff

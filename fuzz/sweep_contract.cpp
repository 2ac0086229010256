// The sweep spec reader's contract (contract.hpp): parse_sweep_spec over TOML text, without a
// base directory (a `base = "file"` is refused, so the fuzzer reads no files), then plan_sweep.
//
// Each input either raises the one-line InputError, or parses into a spec whose case count is
// the product of its dimensions (at most the parser's limit, docs/sweeps.md) and whose canonical
// form (what results.sqlite keeps; inf as "inf") is finite and is read back by
// parse_sweep_spec_json as the same sweep. A spec of at most
// max_planned_cases cases is also planned: plan_sweep raises the one-line InputError (a key path
// that does not fit the base), or gives one case per index, each valid (its scenario_to_json
// finite) or recorded with its one-line error.
#include <cstddef>
#include <exception>
#include <string>
#include <string_view>
#include <typeinfo>

#include "contract.hpp"
#include "standoff/standoff.hpp"
#include "standoff/studies/sweep.hpp"
#include "standoff/studies/sweep_spec.hpp"

namespace standoff::fuzz {
namespace {

using json = nlohmann::json;

// Planning validates every case as a scenario (~0.1 ms each under ASan + UBSan): specs of more
// cases are only parsed, so that an input stays far inside the 1 s hang limit.
constexpr std::size_t max_planned_cases = 256;
// The canonical round trip (canonical(), parse_sweep_spec_json) costs ~20 µs per axis value under
// ASan + UBSan: specs of more values (up to the parser's limits, ~100 000) are only parsed.
constexpr std::size_t max_round_trip_values = 10'000;

std::string unexpected(std::string_view stage, std::string_view what) {
  return std::string(stage) + ": " + excerpt(what);
}

std::string check_spec(const studies::SweepSpec& spec) {
  double product = 1.0;
  for (const studies::SweepDimension& dimension : spec.dimensions) {
    if (dimension.axes.empty()) return "parse: a dimension without axes";
    for (const studies::SweepAxis& axis : dimension.axes) {
      if (axis.values.size() != dimension.size()) {
        return "parse: zip axis " + axis.key + " has " + std::to_string(axis.values.size()) +
               " values, the group " + std::to_string(dimension.size());
      }
    }
    product *= double(dimension.size());
  }
  if (product != double(spec.case_count())) {
    return "parse: case_count() = " + std::to_string(spec.case_count()) + ", the product is " +
           format_value(product);
  }
  if (product > 1e7) return "parse: accepted " + format_value(product) + " cases";
  std::size_t values = 0;
  for (const studies::SweepAxis* axis : spec.axes()) values += axis->values.size();
  if (values > max_round_trip_values) return "";
  json canonical;
  try {
    canonical = spec.canonical();
  } catch (const std::exception& error) {
    return unexpected("canonical", error.what());
  }
  if (const std::string bad = non_finite_path(canonical, "canonical"); !bad.empty()) {
    return "canonical: " + bad + " is not finite";
  }
  try {
    const studies::SweepSpec again = studies::parse_sweep_spec_json(canonical, "canonical", {});
    if (again.canonical() != canonical) {
      return "parse_sweep_spec_json(canonical()) is another sweep: " +
             excerpt(again.canonical().dump());
    }
  } catch (const std::exception& error) {
    return unexpected("parse_sweep_spec_json(canonical()) refused the parsed spec", error.what());
  }
  return "";
}

std::string check_plan(const studies::SweepSpec& spec) {
  const std::size_t count = spec.case_count();
  studies::SweepPlan plan;
  try {
    plan = studies::plan_sweep(spec);
  } catch (const InputError& error) {
    return expected_error(error, "plan_sweep");
  } catch (const std::exception& error) {
    return unexpected(std::string("plan_sweep threw ") + typeid(error).name(), error.what());
  }
  if (plan.cases.size() != count) {
    return "plan_sweep: " + std::to_string(plan.cases.size()) + " cases, expected " +
           std::to_string(count);
  }
  const std::size_t axis_count = spec.axes().size();
  for (std::size_t index = 0; index < count; ++index) {
    const studies::SweepCase& sweep_case = plan.cases[index];
    const std::string where = "plan_sweep: case " + std::to_string(index) + ": ";
    if (sweep_case.index != index) return where + "index " + std::to_string(sweep_case.index);
    if (sweep_case.values.size() != axis_count) {
      return where + std::to_string(sweep_case.values.size()) + " values for " +
             std::to_string(axis_count) + " axes";
    }
    if (sweep_case.scenario.has_value() == !sweep_case.error.empty()) {
      return where + "valid and recorded with an error, or neither: \"" +
             excerpt(sweep_case.error) + "\"";
    }
    if (!sweep_case.scenario) {
      if (!is_one_line(sweep_case.error)) {
        return where + "the error spans lines: \"" + excerpt(sweep_case.error) + "\"";
      }
      continue;
    }
    try {
      const json resolved = scenario_to_json(*sweep_case.scenario);
      if (const std::string bad = non_finite_path(resolved, "scenario"); !bad.empty()) {
        return where + bad + " is not finite";
      }
    } catch (const std::exception& error) {
      return unexpected(where + "scenario_to_json", error.what());
    }
  }
  return "";
}

}  // namespace

std::string check_sweep_input(std::string_view bytes) {
  try {
    studies::SweepSpec spec;
    try {
      spec = studies::parse_sweep_spec(bytes, "fuzz", std::nullopt);
    } catch (const InputError& error) {
      return expected_error(error, "parse");
    } catch (const std::exception& error) {
      return unexpected(std::string("parse_sweep_spec threw ") + typeid(error).name(),
                        error.what());
    }
    if (std::string violation = check_spec(spec); !violation.empty()) return violation;
    if (spec.case_count() > max_planned_cases) return "";
    return check_plan(spec);
  } catch (const std::exception& error) {
    return unexpected("escaped exception", error.what());
  } catch (...) {
    return "escaped exception of a non-standard type";
  }
}

}  // namespace standoff::fuzz

// `standoff policies [NAME]`: what each registered policy does and its own [policy] keys, from
// the policy registry (the same declarations the scenario reader validates against).
#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "standoff/policies/registry.hpp"

namespace standoff::cli {
namespace {

void print_policy(const PolicyDefinition& definition) {
  std::cout << fmt::format("{}\n  {}\n", definition.name, definition.summary);
  std::cout << fmt::format("  flyable: {}{}\n", definition.places_aircraft ? "no" : "yes",
                           definition.places_aircraft
                               ? " (places aircraft, ignoring speed and turn-rate limits)"
                               : " (respects the aircraft's limits)");
  if (definition.depends_on_sensor) {
    std::cout << "  its trajectory depends on the sensor and the information\n";
  }
  std::cout << "  keys: name, standoff_m, separation_deg (or separation_rad)";
  std::cout << (definition.keys.empty() ? ", and none of its own\n" : ", and:\n");
  for (const PolicyKey& key : definition.keys) {
    const std::string value = key.default_value.is_number_float()
                                  ? fmt::format("{}", key.default_value.get<double>())
                                  : key.default_value.dump();
    std::cout << fmt::format("    {} = {}{}\n      {}\n", key.name, value,
                             key.unit.empty() ? "" : fmt::format(" [{}]", key.unit),
                             key.description);
  }
}

}  // namespace

Runner add_policies_command(CLI::App& app) {
  auto name = std::make_shared<std::string>();
  app.footer(
      "Lists the coordination policies a scenario's [policy] name may take, what each does, "
      "and\n"
      "the keys it accepts with their defaults (a key the policy does not declare is an error).\n"
      "Example: standoff policies gvf");
  app.add_option("name", *name, "one policy (default: all)");
  return [name]() {
    if (!name->empty()) {
      print_policy(find_policy(*name));  // InputError with "did you mean" for an unknown name
      return 0;
    }
    bool first = true;
    for (const std::string& policy : available_policies()) {
      if (!first) std::cout << '\n';
      first = false;
      print_policy(find_policy(policy));
    }
    return 0;
  };
}

}  // namespace standoff::cli

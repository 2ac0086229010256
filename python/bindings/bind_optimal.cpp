// The open-loop optimum from Python (optimal/optimum.hpp, docs/optimum.md): standoff.optimize()
// returns an OptimumResult with the trajectory, the controls and the optimiser's record.
#include <string>
#include <vector>

#include "bindings.hpp"
#include "standoff/optimal/optimum.hpp"

namespace standoff::python {

void bind_optimal(py::module_& module) {
  py::class_<OptimumStart>(module, "OptimumStart",
                           "One start of the optimiser: a policy's own commands, what its own "
                           "run scores and what the optimiser made of it.")
      .def_readonly("name", &OptimumStart::name)
      .def_readonly("places_aircraft", &OptimumStart::places_aircraft)
      .def_readonly("simulated", &OptimumStart::simulated)
      .def_readonly("note", &OptimumStart::note)
      .def_readonly("policy_criterion", &OptimumStart::policy_criterion)
      .def_readonly("policy_min_range_m", &OptimumStart::policy_min_range_m)
      .def_readonly("start_criterion", &OptimumStart::start_criterion)
      .def_readonly("start_violation_m", &OptimumStart::start_violation_m)
      .def_readonly("final_criterion", &OptimumStart::final_criterion)
      .def_readonly("final_violation_m", &OptimumStart::final_violation_m)
      .def_readonly("found_feasible", &OptimumStart::found_feasible)
      .def_readonly("evaluations", &OptimumStart::evaluations)
      .def_readonly("stop_reason", &OptimumStart::stop_reason)
      .def_readonly("converged", &OptimumStart::converged);
  py::class_<OptimumResult>(module, "OptimumResult",
                            "The optimum: trajectory (as simulate() returns one), speed_mps and "
                            "turn_rate_radps (blocks x aircraft), criterion and criterion_value, "
                            "starts, max_violation_m, gradient_relative_error, stop_reason.")
      .def_property_readonly("criterion",
                             [](const OptimumResult& r) {
                               return std::string(optimum_criterion_name(r.criterion));
                             })
      .def_readonly("algorithm", &OptimumResult::algorithm)
      .def_readonly("block_steps", &OptimumResult::block_steps)
      .def_readonly("blocks", &OptimumResult::blocks)
      .def_readonly("speed_mps", &OptimumResult::speed_mps)
      .def_readonly("turn_rate_radps", &OptimumResult::turn_rate_radps)
      .def_readonly("trajectory", &OptimumResult::trajectory)
      .def_readonly("criterion_value", &OptimumResult::criterion_value)
      .def_readonly("max_violation_m", &OptimumResult::max_violation_m)
      .def_readonly("best_start", &OptimumResult::best_start)
      .def_readonly("starts", &OptimumResult::starts)
      .def_readonly("evaluations", &OptimumResult::evaluations)
      .def_readonly("gradient_relative_error", &OptimumResult::gradient_relative_error)
      .def_readonly("stop_reason", &OptimumResult::stop_reason)
      .def_readonly("seconds", &OptimumResult::seconds);
  module.def(
      "optimize",
      [](const Scenario& scenario, const std::string& criterion, int block_steps,
         const std::string& algorithm, int max_evaluations, double relative_tolerance,
         std::vector<std::string> starts) {
        OptimumOptions options;
        options.criterion = parse_optimum_criterion(criterion, "criterion");
        options.block_steps = block_steps;
        options.algorithm = algorithm;
        options.max_evaluations = max_evaluations;
        options.relative_tolerance = relative_tolerance;
        options.start_policies = std::move(starts);
        py::gil_scoped_release release;
        return optimize_trajectories(scenario, options);
      },
      py::arg("scenario"), py::arg("criterion") = "log_det", py::arg("block_steps") = 10,
      py::arg("algorithm") = "slsqp", py::arg("max_evaluations") = 3000,
      py::arg("relative_tolerance") = 1e-8, py::arg("starts") = std::vector<std::string>{},
      "The open-loop optimum of the scenario's criterion (docs/optimum.md): the airspeed and "
      "turn-rate histories within the limits, no aircraft inside the minimum standoff at any "
      "epoch, that maximise log det J_K (criterion=\"log_det\") or minimise the trace of the "
      "position bound (\"a_position\") or the final rho_max (\"rho_max\"). NLopt's SLSQP or MMA "
      "from every policy's own commands (`starts`: a subset). Raises ValueError for bad input, "
      "NotImplementedError without NLopt, RuntimeError when the optimiser does not converge "
      "(its reason in the message).");
  module.def("optimizer_available", &optimizer_available,
             "Whether this build has NLopt (standoff.optimize works).");
}

}  // namespace standoff::python

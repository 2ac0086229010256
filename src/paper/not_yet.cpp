// Artifacts whose computation has not landed yet: they say so instead of pretending.
#include "standoff/error.hpp"
#include "standoff/paper/artifacts.hpp"

namespace standoff::paper {
namespace {
[[noreturn]] void not_yet(const char* name) {
  throw NotYetError(std::string(name) + " is not built yet in this version of standoff");
}
}  // namespace
std::vector<Artifact> fig3_and_table1(const ReproduceOptions&) { not_yet("fig3/table1"); }
std::vector<Artifact> fig8_static_offsets(const ReproduceOptions&) { not_yet("fig8"); }
std::vector<Artifact> fig9_uncertainty(const ReproduceOptions&) { not_yet("fig9"); }
std::vector<Artifact> fig10_moving_target(const ReproduceOptions&) { not_yet("fig10"); }
std::vector<Artifact> fig11_final_information(const ReproduceOptions&) { not_yet("fig11"); }
}  // namespace standoff::paper

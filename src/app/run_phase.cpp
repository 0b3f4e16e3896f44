// app/run_phase: Phase <-> the text stored in checkpoints.
#include "app/run_phase.hpp"

#include "core/error.hpp"

namespace tumble::app {

std::string phase_name(Phase p) {
  switch (p) {
    case Phase::settling: return "settling";
    case Phase::settled: return "settled";
    case Phase::rotating: return "rotating";
  }
  return "rotating";  // unreachable: every enumerator is handled above
}

Phase parse_phase(const std::string& name, const std::string& where) {
  for (Phase p : {Phase::settling, Phase::settled, Phase::rotating})
    if (name == phase_name(p)) return p;
  throw InputError(where + ": unknown run phase '" + name + "' (expected settling, settled or rotating)");
}

}  // namespace tumble::app

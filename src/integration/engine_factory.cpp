// integration/engine_factory: make_engine, the one place a run turns a
// backend name into an execution space (core/backend.hpp `with_backend` over
// the generated list of enabled backends). Simulation<Space> itself is
// instantiated in the generated simulation_<backend>.cpp files.
#include <cstdlib>
#include <memory>
#include <string>

#include "core/error.hpp"
#include "integration/device_info.hpp"
#include "integration/memory_estimate.hpp"
#include "integration/simulation_engine.hpp"

namespace tumble {
namespace {

struct MakeEngine {
  const Model& model;
  int pair_lanes;
  bool wall_candidates;
  template <class Space>
  std::unique_ptr<Engine> operator()() const {
    return std::make_unique<SimulationEngine<Space>>(model, pair_lanes, wall_candidates);
  }
};

// TUMBLE_PAIR_LANES, the GPU contact kernel's lane count (a tuning knob for
// `tumble bench`); 0 when unset. A bad value is refused, naming it.
int pair_lanes_from_environment() {
  const char* text = std::getenv("TUMBLE_PAIR_LANES");
  if (!text) return 0;
  char* end = nullptr;
  const long lanes = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || !valid_pair_lanes(lanes))
    throw InputError(std::string("environment TUMBLE_PAIR_LANES='") + text + "': expected one of 1, 2, 4, 8, 16, 32");
  return static_cast<int>(lanes);
}

// TUMBLE_WALL_CANDIDATES=0 evaluates every wall for every particle
// (walls/wall_candidates.hpp; the same run, for comparing speeds); unset or
// 1 keeps the masks. Anything else is refused, naming it.
bool wall_candidates_from_environment() {
  const char* text = std::getenv("TUMBLE_WALL_CANDIDATES");
  if (!text) return true;
  const std::string value = text;
  if (value == "1") return true;
  if (value == "0") return false;
  throw InputError("environment TUMBLE_WALL_CANDIDATES='" + value + "': expected 0 or 1");
}

}  // namespace

std::unique_ptr<Engine> make_engine(const std::string& backend, const Model& model) {
  const int lanes = pair_lanes_from_environment();
  const bool wall_candidates = wall_candidates_from_environment();
  // A GPU's memory is checked before the first allocation (the host's is
  // checked where the particles and grids are made).
  if (const double free = device_free_bytes(backend); free > 0)
    require_device_memory(model, device_description(backend), free);
  return with_backend(backend, MakeEngine{model, lanes, wall_candidates});
}

}  // namespace tumble

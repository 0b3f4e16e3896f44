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
  EngineTuning tuning;
  template <class Space>
  std::unique_ptr<Engine> operator()() const {
    return std::make_unique<SimulationEngine<Space>>(model, tuning);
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

// A switch from the environment: unset or 1 on, 0 off; anything else is
// refused, naming it. TUMBLE_WALL_CANDIDATES=0 evaluates every wall for
// every particle (walls/wall_candidates.hpp), TUMBLE_TOUCH_BITS=0 writes
// every list entry's history at every step (contacts/pair_entry.hpp): the
// same runs, for comparing speeds.
bool switch_from_environment(const char* name) {
  const char* text = std::getenv(name);
  if (!text) return true;
  const std::string value = text;
  if (value == "1") return true;
  if (value == "0") return false;
  throw InputError(std::string("environment ") + name + "='" + value + "': expected 0 or 1");
}

}  // namespace

std::unique_ptr<Engine> make_engine(const std::string& backend, const Model& model) {
  EngineTuning tuning;
  tuning.pair_lanes = pair_lanes_from_environment();
  tuning.wall_candidates = switch_from_environment("TUMBLE_WALL_CANDIDATES");
  tuning.touch_bits = switch_from_environment("TUMBLE_TOUCH_BITS");
  // A GPU's memory is checked before the first allocation (the host's is
  // checked where the particles and grids are made).
  if (const double free = device_free_bytes(backend); free > 0)
    require_device_memory(model, device_description(backend), free);
  return with_backend(backend, MakeEngine{model, tuning});
}

}  // namespace tumble

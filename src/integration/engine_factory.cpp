// integration/engine_factory: make_engine, the one place a run turns a
// backend name into an execution space (core/backend.hpp `with_backend` over
// the generated list of enabled backends). Simulation<Space> itself is
// instantiated in the generated simulation_<backend>.cpp files.
#include <memory>

#include "integration/simulation_engine.hpp"

namespace tumble {
namespace {

struct MakeEngine {
  const Model& model;
  template <class Space>
  std::unique_ptr<Engine> operator()() const {
    return std::make_unique<SimulationEngine<Space>>(model);
  }
};

}  // namespace

std::unique_ptr<Engine> make_engine(const std::string& backend, const Model& model) {
  return with_backend(backend, MakeEngine{model});
}

}  // namespace tumble

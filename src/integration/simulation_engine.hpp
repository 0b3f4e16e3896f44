// integration/simulation_engine: the Engine interface over a
// Simulation<Space>, by forwarding only: the adapter adds no state of its own,
// so a run through it is bitwise the run of the Simulation. Included only by
// engine_factory.cpp, which instantiates it once per enabled backend.
#pragma once
#include <Kokkos_Core.hpp>

#include "core/backend.hpp"
#include "integration/engine.hpp"
#include "integration/simulation.hpp"

namespace tumble {

// The kernels' settings that change only the speed (make_engine reads them
// from the environment, for comparing speeds in one binary).
struct EngineTuning {
  int pair_lanes = 0;           // 0 keeps the backend's default (Simulation::set_pair_lanes)
  bool wall_candidates = true;  // Simulation::set_wall_candidates
  bool touch_bits = true;       // Simulation::set_touch_bits
};

template <class Space>
class SimulationEngine final : public Engine {
 public:
  SimulationEngine(const Model& model, const EngineTuning& tuning) : sim_(model) {
    if (tuning.pair_lanes > 0) sim_.set_pair_lanes(tuning.pair_lanes);
    if (!tuning.wall_candidates) sim_.set_wall_candidates(false);
    if (!tuning.touch_bits) sim_.set_touch_bits(false);
  }

  void run_steps(long count) override { sim_.run_steps(count); }
  double time() const override { return sim_.time(); }
  long step_count() const override { return sim_.step_count(); }
  double dt() const override { return sim_.dt(); }
  int particle_count() const override { return sim_.particle_count(); }
  StepCounters counters() const override {
    StepCounters c = sim_.counters();
    c.wall_history_lost = sim_.wall_history_lost();
    return c;
  }
  BodyMotion body_motion() const override { return sim_.body_motion(); }

  HostParticles download() const override { return sim_.download(); }
  SimulationCheckpoint checkpoint() const override { return sim_.checkpoint(); }
  void restore(const SimulationCheckpoint& c) override { sim_.restore(c); }

  void set_rotation(const RotationSchedule& r) override { sim_.set_rotation(r); }
  void set_species_by_id(const std::vector<int>& species_of_id) override { sim_.set_species_by_id(species_of_id); }
  void rebuild_now(bool reorder) override { sim_.rebuild_now(reorder); }
  void scale_velocities(double factor) override { sim_.scale_velocities(factor); }

  std::vector<ContactRecord> contacts() const override { return sim_.contacts(); }
  double kinetic_energy() const override { return sim_.kinetic_energy(); }
  double max_overlap() const override { return sim_.max_overlap(); }
  double drive_torque() const override { return sim_.drive_torque(); }
  void check_health() const override { sim_.check_health(); }

  std::size_t device_bytes() const override { return sim_.device_bytes(); }
  std::size_t wall_grid_bytes() const override { return sim_.wall_grid_bytes(); }
  int neighbour_entries() const override { return sim_.neighbour_entries(); }
  double wall_candidates_per_particle() const override { return sim_.wall_candidates_per_particle(); }
  bool half_list() const override { return sim_.half_list(); }
  std::vector<std::array<std::int64_t, 2>> neighbour_pairs() const override { return sim_.neighbour_pairs(); }
  ForceProfile profile_forces(int repeats) override { return sim_.profile_forces(repeats); }

  void time_phases(bool on) override { sim_.time_phases(on); }
  PhaseTimes phase_times() const override { return sim_.phase_times(); }

  std::string backend() const override { return backend_name<Space>(); }
  std::string device() const override { return Space::name(); }

  // For device tests that need the Simulation itself.
  Simulation<Space>& simulation() { return sim_; }

 private:
  Simulation<Space> sim_;
};

}  // namespace tumble

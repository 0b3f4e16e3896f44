// integration/engine: the host-facing face of one DEM system, plain C++ (no
// Kokkos), so that the run loops, checkpoints and output of app/ are
// host-only code compiled once, whatever the backend. `make_engine`
// (engine_factory.cpp) is the one place a run chooses its backend; behind it
// sits a Simulation<Space> (integration/simulation_engine.hpp).
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "integration/checkpoint_data.hpp"
#include "integration/contact_record.hpp"
#include "integration/run_figures.hpp"
#include "model/model.hpp"
#include "model/rotation_schedule.hpp"
#include "walls/wall_spec.hpp"

namespace tumble {

class Engine {
 public:
  virtual ~Engine() = default;
  Engine() = default;
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  virtual void run_steps(long count) = 0;
  virtual double time() const = 0;        // s
  virtual long step_count() const = 0;
  virtual double dt() const = 0;          // s
  virtual int particle_count() const = 0;
  virtual StepCounters counters() const = 0;
  virtual BodyMotion body_motion() const = 0;

  virtual HostParticles download() const = 0;
  virtual SimulationCheckpoint checkpoint() const = 0;
  virtual void restore(const SimulationCheckpoint& c) = 0;

  // The schedule's start_time is absolute simulation time.
  virtual void set_rotation(const RotationSchedule& r) = 0;
  // Species of every particle, indexed by global id.
  virtual void set_species_by_id(const std::vector<int>& species_of_id) = 0;
  virtual void rebuild_now(bool reorder) = 0;
  virtual void scale_velocities(double factor) = 0;

  // Every contact of the last force evaluation (Simulation::contacts); only
  // for a model with record_contacts, else std::logic_error.
  virtual std::vector<ContactRecord> contacts() const = 0;
  virtual double kinetic_energy() const = 0;  // J
  virtual double max_overlap() const = 0;     // m
  virtual double drive_torque() const = 0;    // N m about the rotation axis (Simulation::drive_torque)
  // Throws RunAborted when a particle left the vessel or the state holds a NaN/inf.
  virtual void check_health() const = 0;

  virtual std::size_t device_bytes() const = 0;     // everything, the wall grids included
  virtual std::size_t wall_grid_bytes() const = 0;  // the wall grids alone
  virtual int neighbour_entries() const = 0;  // stored entries: one per pair in a half list, two in a full one
  virtual bool half_list() const = 0;
  // Walls the contact kernels evaluate per particle, on average (Simulation::wall_candidates_per_particle).
  virtual double wall_candidates_per_particle() const = 0;
  // (row id, partner id) in list order, global ids.
  virtual std::vector<std::array<std::int64_t, 2>> neighbour_pairs() const = 0;
  virtual ForceProfile profile_forces(int repeats) = 0;
  // Fence and time every phase of a step from now on (benchmarks only).
  virtual void time_phases(bool on) = 0;
  virtual PhaseTimes phase_times() const = 0;

  virtual std::string backend() const = 0;  // "cuda", "openmp" or "serial"
  virtual std::string device() const = 0;   // the execution space as Kokkos names it
};

// An engine for `model` on the backend called `backend`; throws InputError
// naming the enabled backends when it is not one of them.
std::unique_ptr<Engine> make_engine(const std::string& backend, const Model& model);

}  // namespace tumble

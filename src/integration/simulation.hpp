// integration/simulation: one DEM system on one Kokkos execution space: the
// particle arrays, the contact search with its history, the walls and the
// time loop. It owns the device data; the app layer drives it (run length,
// output, checkpoints) and only sees host copies.
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "contacts/cell_grid.hpp"
#include "contacts/cell_order.hpp"
#include "contacts/contact_log.hpp"
#include "contacts/neighbour_list.hpp"
#include "contacts/pair_forces.hpp"
#include "integration/checkpoint_data.hpp"
#include "integration/contact_record.hpp"
#include "integration/run_figures.hpp"
#include "model/model.hpp"
#include "particles/particle_state.hpp"
#include "walls/wall_candidates.hpp"
#include "walls/wall_forces.hpp"
#include "walls/walls.hpp"

namespace tumble {

// Lane counts of the deterministic GPU contact kernel: 1, 2, 4, 8, 16, 32.
inline bool valid_pair_lanes(long lanes) { return lanes >= 1 && lanes <= 32 && (lanes & (lanes - 1)) == 0; }

template <class Space>
class Simulation {
 public:
  explicit Simulation(const Model& model);

  void run_steps(long count);
  // From now on fence and time every phase of a step (benchmarks only:
  // the fences remove the overlap of host and device).
  void time_phases(bool on) { timing_ = on; }
  const PhaseTimes& phase_times() const { return phase_times_; }
  // At most this many steps are launched before the host reads whether the
  // neighbour list went stale (1: after every step). Any value gives
  // bitwise the same run; only the speed differs.
  void set_max_launch_batch(int steps) { max_launch_batch_ = std::max(1, steps); }
  // Vector lanes that share a particle's list row in the deterministic
  // contact kernel (contacts/pair_forces.hpp): 1 by default on every
  // backend (make_engine takes TUMBLE_PAIR_LANES from the environment, a
  // tuning knob for a GPU); valid_pair_lanes says which counts are allowed.
  void set_pair_lanes(int lanes);
  int pair_lanes() const { return pair_lanes_; }
  // Whether the contact kernels evaluate only the walls each particle can
  // reach while the list lasts (walls/wall_candidates.hpp; on by default).
  // Either way gives bitwise the same run; only the speed differs
  // (make_engine reads TUMBLE_WALL_CANDIDATES=0 to compare).
  void set_wall_candidates(bool on);
  // Walls in the candidate masks, on average per particle; the case's wall
  // count when every wall is evaluated (reads the device).
  double wall_candidates_per_particle() const;
  // Whether the one-thread contact kernels keep the list's touch bits
  // (contacts/pair_entry.hpp, TouchBits) and so skip the entries known to
  // hold no history (on by default). Either way gives bitwise the same run;
  // only the speed differs (make_engine reads TUMBLE_TOUCH_BITS=0 to
  // compare).
  void set_touch_bits(bool on) {
    touch_bits_ = on;
    list_.touched_known = false;
  }
  // The most candidates a row keeps in the list build's one-pass search
  // (contacts/neighbour_list.hpp, search_once; 64 by default); 0 gives the
  // two-pass search. Either way gives bitwise the same list (tests).
  void set_candidate_slot_limit(int limit) { list_.candidate_slot_limit = limit; }
  // The list's entries whose touch bit says they hold no history (0 while
  // the bits are not known), and of those the ones that do hold one (a
  // broken promise: 0 unless the bits are wrong). Both read the device.
  typename NeighbourList<Space>::TouchCount touch_bits_count() const { return list_.count_touched(); }
  // Whether this backend and these settings keep them (contacts/pair_forces.hpp).
  bool touch_bits_kept() const { return touch_bits_ && keeps_touch_bits<Space>(model_.accumulation, pair_lanes_); }
  double time() const { return time_; }
  long step_count() const { return counters_.steps; }
  double dt() const { return model_.dt; }
  const Model& model() const { return model_; }
  const StepCounters& counters() const { return counters_; }
  long wall_history_lost() const { return wall_contacts_.lost_count(); }  // reads the device
  BodyMotion body_motion() const { return motion_at(time_); }
  int particle_count() const { return p_.n; }
  int neighbour_entries() const { return list_.entries; }  // stored entries (one per pair in a half list)
  bool half_list() const { return list_.half; }

  HostParticles download() const;
  SimulationCheckpoint checkpoint() const;
  void restore(const SimulationCheckpoint& c);

  // Forces a neighbour-list rebuild, optionally with re-ordering, now (tests).
  void rebuild_now(bool reorder);
  // Overwrites particle velocities (filling: damp a settling bed), in current order.
  void scale_velocities(double factor);
  // Starts (or changes) the body rotation; the schedule's start_time is absolute.
  void set_rotation(const RotationSchedule& r);
  // Sets the species of every particle from a host array indexed by global id.
  void set_species_by_id(const std::vector<int>& species_of_id);

  // Times `repeats` evaluations of the particle-particle and of the wall
  // contacts separately, and list rebuilds (fenced; for benchmarks). The
  // contact histories are restored afterwards; the rebuilds move the
  // displacement reference, so the run's later rebuild times shift.
  ForceProfile profile_forces(int repeats);

  // The neighbour list as (row id, partner id) pairs, global ids, in list
  // order; a half list's entries both ways round (tests compare it with a
  // brute-force search).
  std::vector<std::array<std::int64_t, 2>> neighbour_pairs() const;

  // Every contact of the last force evaluation, each pair once (lower id
  // first), then the wall contacts, sorted by id; only when the model keeps
  // them (Model::record_contacts), else std::logic_error. Empty right after
  // a restore or a forced rebuild, until the next step.
  std::vector<ContactRecord> contacts() const;

  double kinetic_energy() const;
  double max_overlap() const;
  // The torque (N m, about the rotation axis, positive along it) the drive
  // must supply to hold the turning walls against the particles, from the
  // last force evaluation; 0 without walls.
  double drive_torque() const;
  std::size_t device_bytes() const;     // everything, the wall grids included
  std::size_t wall_grid_bytes() const;  // the wall grids and their lower-bound tables

  // Throws RunAborted when a particle left the vessel or the state holds a
  // NaN/inf; called every model.check_every steps and at output times.
  void check_health() const;

 private:
  Model model_;
  ParticleState<Space> p_;
  Kokkos::View<int*, Space> order_;      // re-ordering permutation
  CellOrder<Space> cell_order_;          // its scratch (contacts/cell_order)
  PermuteScratch<Space> permute_scratch_;  // the scratch that re-orders the arrays in place
  CellGrid<Space> grid_;
  NeighbourList<Space> list_;
  PairTable<Space> pairs_;
  WallSet<Space> walls_;
  WallContacts<Space> wall_contacts_;
  ContactLog<Space> log_;  // kept only when model_.record_contacts
  StepCounters counters_;
  PhaseTimes phase_times_;
  bool timing_ = false;
  int max_launch_batch_ = 16;
  // One thread per particle on every backend: the GPU's shared rows (4
  // lanes, the default from 2026-12-15) ran the study case at 4.52e8
  // particle-steps/s on an H100 against 6.80e8 at 1 lane (2026-12-22,
  // benchmarks/RESULTS.md). TUMBLE_PAIR_LANES still selects them.
  int pair_lanes_ = 1;
  bool wall_candidates_ = true;  // wanted (set_wall_candidates)
  bool touch_bits_ = true;       // wanted (set_touch_bits)
  WallSweep wall_sweep_;         // the masks' angle and reach (walls/wall_candidates.hpp)
  bool walls_turn_ = false;      // some wall turns with the body (set with the walls)
  bool walls_unmarked_ = false;  // masks to be made at the next force evaluation (mark_walls_later)
  long steps_since_build_ = 0;  // steps run on the current list
  long last_list_steps_ = 0;    // steps the previous list lasted
  double time_ = 0.0;
  double cell_size_ = 0.0;

  BodyMotion motion_at(double t) const;
  double upload_particles();
  void upload_walls(double r_max);
  void rebuild(bool reorder);
  // The wall candidate masks for the current list (build positions) with
  // the body at `angle`. How rho is had: from the cell grid's box of the
  // build positions (right after a build), measured from them, or kept.
  enum class Reach { from_box, measured, kept };
  void mark_walls(double angle, Reach reach);
  void mark_walls_later();
  void compute_forces();
  void compute_forces_at(double t);
  // The pair and wall contact kernels for these walls and motion, and
  // whether the list's touch bits are known after them (wanted, and kept
  // by the kernel these settings choose): the one place that decides it.
  void evaluate_contacts(const WallSet<Space>& walls, const BodyMotion& motion, const ContactLog<Space>& log = {});
  int batch_size() const;
  // Runs `phase` and, when timing, fences and adds its seconds to `slot`.
  template <class F>
  void timed(double PhaseTimes::*slot, F&& phase);
};

}  // namespace tumble

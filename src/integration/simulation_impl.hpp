// integration/simulation_impl: member definitions of Simulation<Space>,
// included once per enabled backend by the generated simulation_<backend>.cpp.
#pragma once
#include <algorithm>
#include <climits>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "core/backend.hpp"
#include "core/error.hpp"
#include "integration/simulation.hpp"
#include "contacts/cell_order.hpp"
#include "integration/velocity_verlet.hpp"
#include "particles/checkpoint_checks.hpp"
#include "particles/particle_transfer.hpp"

namespace tumble {
namespace detail {

template <class T, class View>
std::vector<T> to_host_vector(const View& v, std::size_t count) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  std::vector<T> out(count);
  const T* data = h.data();
  std::copy(data, data + std::min<std::size_t>(count, h.size()), out.begin());
  return out;
}

// Copies a host vector into (the leading part of) a contiguous device View.
template <class View, class T>
void from_host_vector(const View& v, const std::vector<T>& values) {
  auto h = Kokkos::create_mirror_view(v);
  std::copy(values.begin(), values.end(), h.data());
  Kokkos::deep_copy(v, h);
}

// Mixed contact constants for every (a, b) of two material lists, [a * |b| + b],
// with each pair's constants from the model (class default or override).
template <class Space>
Kokkos::View<laws::PairParams*, Space> pair_table(const char* label, const std::vector<laws::Material>& a,
                                                  const std::vector<laws::Material>& b, const Model& model, bool wall) {
  Kokkos::View<laws::PairParams*, Space> table(std::string(label), std::max<std::size_t>(1, a.size() * b.size()));
  auto h = Kokkos::create_mirror_view(table);
  const laws::Interaction& class_default = wall ? model.particle_wall : model.particle_particle;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      h(i * b.size() + j) = laws::mix(a[i], b[j],
                                      interaction_between(model.material_pairs, class_default, static_cast<int>(i),
                                                          static_cast<int>(j), wall));
  Kokkos::deep_copy(table, h);
  return table;
}

}  // namespace detail

// The particles of the model into the device records; returns the largest radius.
template <class Space>
double Simulation<Space>::upload_particles() {
  const int n = static_cast<int>(model_.particles.size());
  p_.allocate(n);
  auto pos = Kokkos::create_mirror_view(p_.pos);
  auto vel = Kokkos::create_mirror_view(p_.vel);
  auto spin = Kokkos::create_mirror_view(p_.spin);
  auto ii = Kokkos::create_mirror_view(p_.inv_inertia);
  auto sp = Kokkos::create_mirror_view(p_.species);
  auto id = Kokkos::create_mirror_view(p_.id);
  double r_max = 0.0;
  for (int i = 0; i < n; ++i) {
    const ParticleSpec& s = model_.particles[i];
    if (s.material < 0 || s.material >= static_cast<int>(model_.particle_materials.size()))
      throw InputError("particle " + std::to_string(i) + ": unknown material index");
    const double mass = model_.particle_materials[s.material].density * 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
    const double row_pos[4] = {s.x.x, s.x.y, s.x.z, s.radius};
    const double row_vel[4] = {s.v.x, s.v.y, s.v.z, 1.0 / mass};
    const double row_spin[4] = {s.w.x, s.w.y, s.w.z, static_cast<double>(s.material)};
    for (int k = 0; k < 4; ++k) {
      pos(i, k) = row_pos[k];
      vel(i, k) = row_vel[k];
      spin(i, k) = row_spin[k];
    }
    ii(i) = 1.0 / (0.4 * mass * s.radius * s.radius);  // solid sphere, I = 2/5 m R^2
    sp(i) = s.species;
    id(i) = i;
    r_max = std::max(r_max, s.radius);
  }
  Kokkos::deep_copy(p_.pos, pos);
  Kokkos::deep_copy(p_.vel, vel);
  Kokkos::deep_copy(p_.spin, spin);
  Kokkos::deep_copy(p_.inv_inertia, ii);
  Kokkos::deep_copy(p_.species, sp);
  Kokkos::deep_copy(p_.id, id);
  return r_max;
}

// The walls of the model: specs, and the grids as narrow bands
// (walls/grid_band.hpp) concatenated into one slot and one node array. The
// band keeps every block a particle of radius up to r_max can touch a wall
// from.
template <class Space>
void Simulation<Space>::upload_walls(double r_max) {
  const int nwm = static_cast<int>(model_.wall_materials.size());
  walls_.count = static_cast<int>(model_.walls.size());
  walls_.specs = Kokkos::View<WallSpec*, Space>("tumble::Walls::specs", std::max(1, walls_.count));
  auto specs = Kokkos::create_mirror_view(walls_.specs);
  std::vector<int> slots;
  std::vector<unsigned char> deep_far;
  std::vector<BandNode> nodes;
  walls_turn_ = false;
  for (int k = 0; k < walls_.count; ++k) {
    WallSpec s = model_.walls[k].spec;
    walls_turn_ = walls_turn_ || s.rotating;
    if (s.material < 0 || s.material >= nwm) throw InputError("wall '" + model_.walls[k].name + "': unknown material");
    if (s.kind == WallKind::grid) {
      const auto& w = model_.walls[k];
      GridBand band;
      try {
        band = build_grid_band(s.grid, w.phi, w.grad, r_max);
      } catch (const InputError& e) {
        throw InputError("wall '" + w.name + "': " + e.what());
      }
      std::copy(band.blocks, band.blocks + 3, s.blocks);
      s.slot_offset = static_cast<long>(slots.size());
      const int first = static_cast<int>(nodes.size() / band_block_nodes);
      for (int slot : band.slot) slots.push_back(slot >= 0 ? slot + first : slot);
      const std::vector<unsigned char> deep = deep_far_blocks(band, s.containment);
      deep_far.insert(deep_far.end(), deep.begin(), deep.end());
      nodes.insert(nodes.end(), band.nodes.begin(), band.nodes.end());
    }
    specs(k) = s;
  }
  Kokkos::deep_copy(walls_.specs, specs);
  walls_.band_slot = Kokkos::View<int*, Space>("tumble::Walls::band_slot", std::max<std::size_t>(1, slots.size()));
  walls_.band_nodes =
      Kokkos::View<BandNode*, Space>("tumble::Walls::band_nodes", std::max<std::size_t>(1, nodes.size()));
  auto hs = Kokkos::create_mirror_view(walls_.band_slot);
  auto hn = Kokkos::create_mirror_view(walls_.band_nodes);
  std::copy(slots.begin(), slots.end(), hs.data());
  std::copy(nodes.begin(), nodes.end(), hn.data());
  Kokkos::deep_copy(walls_.band_slot, hs);
  walls_.band_deep_far =
      Kokkos::View<unsigned char*, Space>("tumble::Walls::band_deep_far", std::max<std::size_t>(1, deep_far.size()));
  auto hd = Kokkos::create_mirror_view(walls_.band_deep_far);
  std::copy(deep_far.begin(), deep_far.end(), hd.data());
  Kokkos::deep_copy(walls_.band_deep_far, hd);
  Kokkos::deep_copy(walls_.band_nodes, hn);
}

template <class Space>
void Simulation<Space>::set_pair_lanes(int lanes) {
  if (!valid_pair_lanes(lanes))
    throw InputError("pair lanes: " + std::to_string(lanes) + " is not one of 1, 2, 4, 8, 16, 32");
  pair_lanes_ = lanes;
}

template <class Space>
Simulation<Space>::Simulation(const Model& model) : model_(model) {
  const int n = static_cast<int>(model.particles.size());
  if (model.dt <= 0.0) throw InputError("simulation: time step must be > 0");
  constexpr bool host = runs_on_host<Space>;
  // The list layout (model/accumulation.hpp): "auto" is the half list on
  // the CPU backends and the full list on a GPU.
  const bool deterministic = model.accumulation == Accumulation::deterministic;
  list_.half = uses_half_list(model.accumulation, model.pair_list, host);
  list_.transposed = list_.half && deterministic;
  const double r_max = upload_particles();
  list_.skin = model.skin > 0.0 ? model.skin : 0.4 * r_max;  // 0.2 diameters: measured best of 0.1, 0.2, 0.3 d
  cell_size_ = std::max(2.0 * r_max + list_.skin, 1e-12);

  // Material pair tables.
  const int nm = static_cast<int>(model.particle_materials.size());
  const int nwm = static_cast<int>(model.wall_materials.size());
  pairs_.materials = nm;
  pairs_.params = detail::pair_table<Space>("tumble::Contacts::pair_table", model.particle_materials,
                                            model.particle_materials, model, false);
  wall_contacts_.wall_materials = nwm;
  wall_contacts_.params = detail::pair_table<Space>("tumble::Walls::pair_table", model.particle_materials,
                                                    model.wall_materials, model, true);

  upload_walls(r_max);
  if (walls_.count > WallContacts<Space>::max_walls)
    throw InputError("simulation: " + std::to_string(walls_.count) + " walls, at most " +
                     std::to_string(WallContacts<Space>::max_walls));
  wall_contacts_.allocate(n, walls_.count);

  if (n > 0) {
    rebuild(model.reorder_every > 0);
    compute_forces();
  }
}

template <class Space>
BodyMotion Simulation<Space>::motion_at(double t) const {
  BodyMotion m;
  const RotationSchedule& r = model_.rotation;
  m.axis = r.axis;
  m.centre = r.centre;
  m.omega = r.speed_at(t);
  m.rotation = rotation_about(r.axis, r.angle_at(t));
  return m;
}

template <class Space>
void Simulation<Space>::rebuild(bool reorder) {
  list_.keep_for_transfer(p_);
  grid_.bin(p_, cell_size_);
  if (reorder) {
    // Neighbours in space become neighbours in memory (contacts/cell_order).
    if (static_cast<int>(order_.extent(0)) != p_.n) order_ = Kokkos::View<int*, Space>("tumble::particles::order", p_.n);
    cell_order_(grid_, order_);
    permute_particles(p_, order_, permute_scratch_);
    permute_wall_history(wall_contacts_, order_, permute_scratch_);
    grid_.bin(p_, cell_size_);
    ++counters_.reorders;
  }
  list_.build(p_, grid_);
  mark_walls(model_.rotation.angle_at(time_), Reach::from_box);
  log_.valid = false;  // its rows follow the old list and order until the next force evaluation
  ++counters_.list_builds;
  last_list_steps_ = steps_since_build_;
  steps_since_build_ = 0;
}

// The margin is the skin: half for the particles' own moves since the
// build, half for the walls' turn (wall_sweep_.allowance), with a
// millionth more for the rounding of the distances.
template <class Space>
void Simulation<Space>::mark_walls(double angle, Reach reach) {
  wall_contacts_.use_candidates = false;
  walls_unmarked_ = false;
  if (!wall_candidates_ || walls_.count == 0 || walls_.count > WallContacts<Space>::max_masked_walls || p_.n == 0) return;
  const RotationSchedule& r = model_.rotation;
  BodyMotion body;
  body.axis = r.axis;
  body.centre = r.centre;
  body.rotation = rotation_about(r.axis, angle);
  if (reach != Reach::kept) {
    // The box's corners bound rho from above without another wait for
    // the device (the binning already read the box back).
    wall_sweep_.rho = !walls_turn_             ? 0.0
                      : reach == Reach::from_box ? box_reach(grid_.box.lo, grid_.box.hi, body)
                                                 : wall_sweep_reach(list_.x_at_build, p_.n, body);
  }
  wall_sweep_.angle = angle;
  wall_sweep_.allowance = 0.5 * list_.skin;
  mark_wall_candidates(p_, list_.x_at_build, list_.stale, walls_, wall_contacts_, body, list_.skin * (1.0 + 1e-6));
  wall_contacts_.use_candidates = true;
  ++counters_.wall_markings;
}

// Masks made later, at the next force evaluation, from the angle it turns
// the body to: a mark frees the slots of the walls it leaves out, which is
// right only at an angle the forces are then evaluated at (a new schedule
// may put the body at another angle now: a resumed run restores its state
// before it sets its rotation again). Until then every wall is evaluated.
template <class Space>
void Simulation<Space>::mark_walls_later() {
  wall_contacts_.use_candidates = false;
  walls_unmarked_ = true;
}

template <class Space>
void Simulation<Space>::set_wall_candidates(bool on) {
  wall_candidates_ = on;
  mark_walls_later();
}

// A new schedule turns the body by another law (and maybe about another
// axis): the masks and their reach are made again for it.
template <class Space>
void Simulation<Space>::set_rotation(const RotationSchedule& r) {
  model_.rotation = r;
  mark_walls_later();
}

template <class Space>
double Simulation<Space>::wall_candidates_per_particle() const {
  if (!wall_contacts_.use_candidates) return walls_.count;
  const auto mask = wall_contacts_.candidates;
  long total = 0;
  Kokkos::parallel_reduce(
      "tumble::Walls::count_candidates", Kokkos::RangePolicy<Space>(0, p_.n),
      KOKKOS_LAMBDA(int i, long& sum) {
        for (unsigned bits = mask(i); bits != 0; bits &= bits - 1) ++sum;
      },
      total);
  return p_.n > 0 ? static_cast<double>(total) / p_.n : 0.0;
}

template <class Space>
void Simulation<Space>::rebuild_now(bool reorder) {
  rebuild(reorder);
}

template <class Space>
template <class F>
void Simulation<Space>::timed(double PhaseTimes::*slot, F&& phase) {
  if (!timing_) {
    phase();
    return;
  }
  Kokkos::fence();
  Kokkos::Timer timer;
  phase();
  Kokkos::fence();
  phase_times_.*slot += timer.seconds();
}

template <class Space>
void Simulation<Space>::compute_forces() {
  compute_forces_at(time_);
}

template <class Space>
void Simulation<Space>::compute_forces_at(double t) {
  // The masks, when none were made since a restore or a new schedule, or
  // when the walls turned too far for them since they were made: made at
  // this angle (walls/wall_candidates.hpp; skipped on the device when the
  // list is stale, and then the rebuild makes them).
  if (walls_unmarked_) {
    mark_walls(model_.rotation.angle_at(t), Reach::measured);
  } else if (wall_contacts_.use_candidates && wall_sweep_.rho > 0.0) {
    const double angle = model_.rotation.angle_at(t);
    if (wall_sweep_.sweep_to(angle) > wall_sweep_.allowance) mark_walls(angle, Reach::kept);
  }
  if (model_.record_contacts) {
    // Sized to the list's capacity and the wall slots, grown with them.
    const std::size_t entries = list_.partners.extent(0), slots = std::size_t(p_.n) * walls_.count;
    if (log_.pairs.extent(0) < entries) log_.pairs = ContactLogView<Space>("tumble::Contacts::pair_log", entries);
    if (log_.walls.extent(0) < slots) log_.walls = ContactLogView<Space>("tumble::Walls::contact_log", slots);
    log_.valid = true;
  }
  evaluate_contacts(walls_, motion_at(t), log_);
}

template <class Space>
void Simulation<Space>::evaluate_contacts(const WallSet<Space>& walls, const BodyMotion& motion,
                                          const ContactLog<Space>& log) {
  compute_contact_forces(p_, list_, pairs_, walls, wall_contacts_, motion, model_.gravity, model_.dt,
                         model_.accumulation, pair_lanes_, log);
  // Known from here on when the kernel kept them: a kernel skipped for a
  // stale list leaves them as they were, and the rebuild that follows
  // makes them unknown again.
  list_.touched_known = touch_bits_kept();
}

// Kick-drift-kick, with the closing half kick of each step fused into the
// next step's advance (integration/velocity_verlet.hpp): per step one
// integration kernel and one contact kernel. The steps are launched in
// batches, and the rebuild flag is read once per batch instead of once per
// step: a host wait costs about as much as a step of the study's case on a
// GPU. When a step of the batch finds the list stale, the kernels after it
// do nothing; the host then rebuilds the list and goes on from that step,
// so the run is bitwise the one that checks after every step (tested).
// A stretch of fused steps ends where the state must be whole: at the end
// of the call and at every health check.
template <class Space>
void Simulation<Space>::run_steps(long count) {
  const double dt = model_.dt;
  const double skin2 = list_.skin * list_.skin;
  for (long done = 0; done < count;) {
    long stretch = count - done;
    if (model_.check_every > 0) stretch = std::min<long>(stretch, model_.check_every - counters_.steps % model_.check_every);
    for (long s = 0; s < stretch;) {
      if (!list_.built_for(p_.n)) timed(&PhaseTimes::list_build, [&] { rebuild(false); });
      // Rebuilt each batch: a rebuild or re-ordering replaces the list's views.
      const DisplacementCheck<Space> now{list_.x_at_build, list_.stale, skin2};
      const int batch = static_cast<int>(std::min<long>(stretch - s, timing_ ? 1 : batch_size()));
      double t = time_;
      for (int k = 1; k <= batch; ++k) {
        timed(&PhaseTimes::integration, [&] { advance(p_, s + k == 1 ? 1 : 2, 0.5 * dt, dt, now, k); });
        t += dt;
        timed(&PhaseTimes::contacts, [&] { compute_forces_at(t); });
      }
      int stale = 0;
      timed(&PhaseTimes::host_wait, [&] { stale = list_.stale_position(); });
      const int ran = stale == 0 ? batch : stale;  // steps whose drift happened
      for (int k = 0; k < ran; ++k) time_ += dt;  // the same sums as t above
      counters_.steps += ran;
      steps_since_build_ += ran;
      s += ran;
      if (stale != 0) {
        const bool reorder = model_.reorder_every > 0 && (list_.builds % model_.reorder_every) == 0;
        timed(&PhaseTimes::list_build, [&] { rebuild(reorder); });
        timed(&PhaseTimes::contacts, [&] { compute_forces(); });
      }
    }
    timed(&PhaseTimes::integration, [&] { kick(p_, 0.5 * dt); });
    done += stretch;
    if (timing_) phase_times_.steps += stretch;
    if (model_.check_every > 0 && counters_.steps % model_.check_every == 0)
      timed(&PhaseTimes::health, [&] { check_health(); });
  }
}

// Steps launched before the rebuild flag is read. A batch that ends in a
// rebuild launches on average half a batch of kernels that do nothing, so
// the batch follows the list's lifetime: half the steps the last list
// lasted, at most max_launch_batch_ (1 checks after every step).
template <class Space>
int Simulation<Space>::batch_size() const {
  const long half_life = std::max<long>(1, last_list_steps_ / 2);
  return static_cast<int>(std::min<long>(max_launch_batch_, half_life));
}

template <class Space>
void Simulation<Space>::check_health() const {
  long long escape = WallContacts<Space>::no_escape;
  Kokkos::deep_copy(escape, wall_contacts_.escape);
  const auto x = p_.pos;
  const auto v = p_.vel;
  const auto w = p_.spin;
  int bad = INT_MAX;
  Kokkos::parallel_reduce(
      "tumble::Simulation::finite_check", Kokkos::RangePolicy<Space>(0, p_.n),
      KOKKOS_LAMBDA(int i, int& m) {
        bool ok = true;
        for (int k = 0; k < 3; ++k) ok = ok && std::isfinite(x(i, k)) && std::isfinite(v(i, k)) && std::isfinite(w(i, k));
        if (!ok && i < m) m = i;
      },
      Kokkos::Min<int>(bad));
  if (bad == INT_MAX && escape == WallContacts<Space>::no_escape) return;
  // Whole arrays to the host (a strided subview cannot be copied out of
  // device memory); this happens once, when the run stops.
  const auto ids = detail::to_host_vector<std::int64_t>(p_.id, p_.n);
  const auto pos = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p_.pos);
  auto describe = [&](int i) {
    std::ostringstream s;
    s << "particle id " << ids[i] << " at (" << pos(i, 0) << ", " << pos(i, 1) << ", " << pos(i, 2)
      << ") m, step " << counters_.steps << ", time " << time_ << " s";
    return s.str();
  };
  if (bad != INT_MAX) throw RunAborted("non-finite state (NaN or inf): " + describe(bad));
  const int nw = walls_.count;
  const long long id = escape / nw;
  const int i = static_cast<int>(std::find(ids.begin(), ids.end(), id) - ids.begin());
  throw RunAborted("a particle left the free volume through wall '" + model_.walls[escape % nw].name + "': " + describe(i));
}

template <class Space>
HostParticles Simulation<Space>::download() const {
  StateArrays a;
  download_fields(p_, a);
  const auto rows = static_cast<std::size_t>(p_.n);
  // Each field's host vector is moved, not copied, into HostParticles.
  auto take = [&](auto& tables, const char* name, int cols) {
    StateArrays::get(tables, name, rows, cols);
    return std::move(tables.at(name).values);
  };
  HostParticles h;
  h.n = p_.n;
  h.x = take(a.reals, "x", 3);
  h.v = take(a.reals, "v", 3);
  h.w = take(a.reals, "w", 3);
  h.force = take(a.reals, "force", 3);
  h.torque = take(a.reals, "torque", 3);
  h.radius = take(a.reals, "radius", 1);
  const auto material = take(a.int32s, "material", 1);
  const auto species = take(a.int32s, "species", 1);
  h.material.assign(material.begin(), material.end());
  h.species.assign(species.begin(), species.end());
  h.id = take(a.int64s, "id", 1);
  return h;
}

template <class Space>
SimulationCheckpoint Simulation<Space>::checkpoint() const {
  SimulationCheckpoint c;
  c.n = p_.n;
  download_fields(p_, c.arrays);
  list_.save(c.arrays);
  wall_contacts_.save(c.arrays, p_.n, walls_.count);
  c.time = time_;
  c.step = counters_.steps;
  c.list_builds = list_.builds;
  return c;
}

// Everything read back is checked before it can index an array
// (particles/checkpoint_checks, contacts/saved_list): ids a permutation of
// 0..n-1, materials known, list rows and partners in range, every array of
// the size the case implies. A damaged file is refused with what is wrong,
// never run.
template <class Space>
void Simulation<Space>::restore(const SimulationCheckpoint& c) {
  const int n = c.n;
  if (n != p_.n) throw InputError("checkpoint holds " + std::to_string(n) + " particles, the case " + std::to_string(p_.n));
  try {
    check_particle_arrays(c.arrays, n, static_cast<int>(model_.particle_materials.size()), walls_.count);
    upload_fields(p_, c.arrays);
    list_.restore(c.arrays, n, c.list_builds);
    wall_contacts_.restore(c.arrays, n, walls_.count);
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("checkpoint: ") + e.what());
  }
  time_ = c.time;
  // From the restored list's build positions at the next evaluation's
  // angle: the masks change no force, so wherever they are made the run
  // continues bit for bit.
  mark_walls_later();
  counters_.steps = c.step;
  log_.valid = false;  // the forces came from the file, not from an evaluation here
}

template <class Space>
void Simulation<Space>::scale_velocities(double factor) {
  const auto v = p_.vel;
  const auto w = p_.spin;
  Kokkos::parallel_for(
      "tumble::Simulation::scale_velocities", Kokkos::RangePolicy<Space>(0, p_.n), KOKKOS_LAMBDA(int i) {
        for (int k = 0; k < 3; ++k) {
          v(i, k) *= factor;
          w(i, k) *= factor;
        }
      });
}

template <class Space>
void Simulation<Space>::set_species_by_id(const std::vector<int>& species_of_id) {
  if (species_of_id.size() != static_cast<std::size_t>(p_.n))
    throw std::invalid_argument("set_species_by_id: " + std::to_string(species_of_id.size()) + " species for " +
                                std::to_string(p_.n) + " particles");
  Kokkos::View<int*, Space> by_id("tumble::Simulation::species_of_id", p_.n);
  detail::from_host_vector(by_id, species_of_id);
  const auto id = p_.id;
  const auto sp = p_.species;
  Kokkos::parallel_for(
      "tumble::Simulation::set_species", Kokkos::RangePolicy<Space>(0, p_.n),
      KOKKOS_LAMBDA(int i) { sp(i) = by_id(id(i)); });
}

template <class Space>
ForceProfile Simulation<Space>::profile_forces(int repeats) {
  decltype(list_.history) pair_history("tumble::profile::pair_history", list_.history.extent(0));
  decltype(wall_contacts_.history) wall_history("tumble::profile::wall_history", wall_contacts_.history.extent(0));
  decltype(wall_contacts_.tags) wall_tags("tumble::profile::wall_tags", wall_contacts_.tags.extent(0));
  WallSet<Space> no_walls = walls_;  // the pair contacts alone
  no_walls.count = 0;
  Kokkos::deep_copy(pair_history, list_.history);
  Kokkos::deep_copy(wall_history, wall_contacts_.history);
  Kokkos::deep_copy(wall_tags, wall_contacts_.tags);
  unsigned long long wall_lost = 0;  // the repeats below would count a lost contact again
  Kokkos::deep_copy(wall_lost, wall_contacts_.lost);
  const BodyMotion motion = motion_at(time_);
  Kokkos::fence();
  Kokkos::Timer timer;
  for (int r = 0; r < repeats; ++r) evaluate_contacts(no_walls, motion);
  Kokkos::fence();
  ForceProfile t;
  t.pair_seconds = timer.seconds() / repeats;
  timer.reset();
  for (int r = 0; r < repeats; ++r) compute_wall_forces(p_, walls_, wall_contacts_, motion, model_.dt);
  Kokkos::fence();
  t.wall_seconds = timer.seconds() / repeats;
  Kokkos::deep_copy(list_.history, pair_history);
  list_.touched_known = false;  // they follow the repeats, not the history put back
  Kokkos::deep_copy(wall_contacts_.history, wall_history);
  Kokkos::deep_copy(wall_contacts_.tags, wall_tags);
  Kokkos::deep_copy(wall_contacts_.lost, wall_lost);
  Kokkos::fence();
  timer.reset();
  for (int r = 0; r < repeats; ++r) rebuild(false);
  Kokkos::fence();
  t.build_seconds = timer.seconds() / repeats;
  compute_forces();
  return t;
}

template <class Space>
std::vector<std::array<std::int64_t, 2>> Simulation<Space>::neighbour_pairs() const {
  const auto ids = detail::to_host_vector<std::int64_t>(p_.id, p_.n);
  const auto off = detail::to_host_vector<int>(list_.offsets, p_.n + 1);
  const auto part = detail::to_host_vector<int>(list_.partners, list_.entries);
  std::vector<std::array<std::int64_t, 2>> pairs;
  pairs.reserve(part.size());
  for (int i = 0; i < p_.n; ++i)
    for (int e = off[i]; e < off[i + 1]; ++e) {
      pairs.push_back({ids[i], ids[part[e]]});
      if (list_.half) pairs.push_back({ids[part[e]], ids[i]});  // the row the half list leaves out
    }
  return pairs;
}

template <class Space>
std::vector<ContactRecord> Simulation<Space>::contacts() const {
  if (!model_.record_contacts) throw std::logic_error("Simulation::contacts: the model does not record contacts");
  std::vector<ContactRecord> out;
  if (!log_.valid || p_.n == 0) return out;
  using C = ContactLogColumns;
  const auto ids = detail::to_host_vector<std::int64_t>(p_.id, p_.n);
  const auto off = detail::to_host_vector<int>(list_.offsets, p_.n + 1);
  const auto part = detail::to_host_vector<int>(list_.partners, list_.entries);
  const auto pairs = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), log_.pairs);
  const auto walls = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), log_.walls);
  auto record = [&](const auto& log, std::size_t row, std::int64_t a, std::int64_t b, int wall, double sign) {
    ContactRecord r;
    r.a = a;
    r.b = b;
    r.wall = wall;
    r.overlap = log(row, C::overlap);
    r.normal_force = log(row, C::normal_force);
    for (int k = 0; k < 3; ++k) {
      r.tangential[k] = sign * log(row, C::tangential + k);
      r.normal[k] = sign * log(row, C::normal + k);
    }
    out.push_back(r);
  };
  for (int i = 0; i < p_.n; ++i)
    for (int e = off[i]; e < off[i + 1]; ++e) {
      if (pairs(e, C::touching) == 0.0) continue;
      const std::int64_t a = ids[i], b = ids[part[e]];
      if (a < b) record(pairs, e, a, b, -1, 1.0);
      // A full list holds the pair in both rows: the lower id's row speaks
      // for it. A half list holds it once: seen from the higher id, turned
      // round (the opposite tangential force and normal, the same overlap
      // and normal force).
      else if (list_.half) record(pairs, e, b, a, -1, -1.0);
    }
  for (int i = 0; i < p_.n; ++i)
    for (int k = 0; k < walls_.count; ++k) {
      const std::size_t row = std::size_t(i) * walls_.count + k;
      if (walls(row, C::touching) != 0.0) record(walls, row, ids[i], -1, k, 1.0);
    }
  // Pairs, then walls, each by ids: independent of the particle order and
  // the list layout.
  std::sort(out.begin(), out.end(), [](const ContactRecord& x, const ContactRecord& y) {
    if ((x.wall >= 0) != (y.wall >= 0)) return x.wall < 0;
    if (x.a != y.a) return x.a < y.a;
    return x.wall >= 0 ? x.wall < y.wall : x.b < y.b;
  });
  return out;
}

template <class Space>
double Simulation<Space>::kinetic_energy() const {
  const auto v = p_.vel;
  const auto w = p_.spin;
  const auto ii = p_.inv_inertia;
  double e = 0.0;
  Kokkos::parallel_reduce(
      "tumble::Simulation::kinetic_energy", Kokkos::RangePolicy<Space>(0, p_.n),
      KOKKOS_LAMBDA(int i, double& sum) {
        const double v2 = v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1) + v(i, 2) * v(i, 2);
        const double w2 = w(i, 0) * w(i, 0) + w(i, 1) * w(i, 1) + w(i, 2) * w(i, 2);
        sum += 0.5 * v2 / v(i, 3) + 0.5 * w2 / ii(i);
      },
      e);
  return e;
}

template <class Space>
double Simulation<Space>::drive_torque() const {
  const auto d = wall_contacts_.drive;
  double sum = 0.0;
  if (walls_.count == 0) return sum;
  Kokkos::parallel_reduce(
      "tumble::Simulation::drive_torque", Kokkos::RangePolicy<Space>(0, p_.n),
      KOKKOS_LAMBDA(int i, double& total) { total += d(i); }, sum);
  return sum;
}

template <class Space>
double Simulation<Space>::max_overlap() const {
  const auto p = p_;
  const auto off = list_.offsets;
  const auto part = list_.partners;
  double m = 0.0;
  Kokkos::parallel_reduce(
      "tumble::Simulation::max_overlap", Kokkos::RangePolicy<Space>(0, p_.n),
      KOKKOS_LAMBDA(int i, double& mx) {
        for (int e = off(i); e < off(i + 1); ++e) {
          const int j = part(e);
          const Vec3 d = load3(p.pos, j) - load3(p.pos, i);
          const double o = p.pos(i, 3) + p.pos(j, 3) - norm(d);
          if (o > mx) mx = o;
        }
      },
      Kokkos::Max<double>(m));
  return m;
}

template <class Space>
std::size_t Simulation<Space>::wall_grid_bytes() const {
  return walls_.band_slot.extent(0) * (sizeof(int) + sizeof(unsigned char)) + walls_.band_nodes.extent(0) * sizeof(BandNode);
}

template <class Space>
std::size_t Simulation<Space>::device_bytes() const {
  return p_.bytes() + list_.bytes() + wall_grid_bytes() + wall_contacts_.bytes() +
         (grid_.cell_start.extent(0) + 2 * grid_.cell_of.extent(0) + order_.extent(0)) * sizeof(int) +
         cell_order_.bytes() + permute_scratch_.span() * sizeof(double);
}

}  // namespace tumble

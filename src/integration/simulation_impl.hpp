// integration/simulation_impl: member definitions of Simulation<Space>,
// included once per enabled backend by the generated simulation_<backend>.cpp.
#pragma once
#include <algorithm>
#include <climits>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "integration/simulation.hpp"
#include "contacts/cell_order.hpp"
#include "integration/velocity_verlet.hpp"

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

// Vector Views are [n][3]; the host layout is always row-major xyz.
template <class View>
std::vector<double> vectors_to_host(const View& v, int n) {
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  std::vector<double> out(3 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) out[3 * i + k] = h(i, k);
  return out;
}
template <class View>
void vectors_from_host(const View& v, const std::vector<double>& values, int n) {
  auto h = Kokkos::create_mirror_view(v);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) h(i, k) = values[3 * i + k];
  Kokkos::deep_copy(v, h);
}

// Mixed contact constants for every (a, b) of two material lists, [a * |b| + b].
template <class Space>
Kokkos::View<laws::PairParams*, Space> pair_table(const char* label, const std::vector<laws::Material>& a,
                                                  const std::vector<laws::Material>& b, const laws::Interaction& in) {
  Kokkos::View<laws::PairParams*, Space> table(std::string(label), std::max<std::size_t>(1, a.size() * b.size()));
  auto h = Kokkos::create_mirror_view(table);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) h(i * b.size() + j) = laws::mix(a[i], b[j], in);
  Kokkos::deep_copy(table, h);
  return table;
}

}  // namespace detail

template <class Space>
Simulation<Space>::Simulation(const Model& model) : model_(model) {
  const int n = static_cast<int>(model.particles.size());
  if (model.dt <= 0.0) throw InputError("simulation: time step must be > 0");
  p_.allocate(n);
  {
    auto x = Kokkos::create_mirror_view(p_.x);
    auto v = Kokkos::create_mirror_view(p_.v);
    auto w = Kokkos::create_mirror_view(p_.w);
    auto r = Kokkos::create_mirror_view(p_.radius);
    auto im = Kokkos::create_mirror_view(p_.inv_mass);
    auto ii = Kokkos::create_mirror_view(p_.inv_inertia);
    auto mat = Kokkos::create_mirror_view(p_.material);
    auto sp = Kokkos::create_mirror_view(p_.species);
    auto id = Kokkos::create_mirror_view(p_.id);
    double r_max = 0.0;
    for (int i = 0; i < n; ++i) {
      const ParticleSpec& s = model.particles[i];
      if (s.material < 0 || s.material >= static_cast<int>(model.particle_materials.size()))
        throw InputError("particle " + std::to_string(i) + ": unknown material index");
      x(i, 0) = s.x.x; x(i, 1) = s.x.y; x(i, 2) = s.x.z;
      v(i, 0) = s.v.x; v(i, 1) = s.v.y; v(i, 2) = s.v.z;
      w(i, 0) = s.w.x; w(i, 1) = s.w.y; w(i, 2) = s.w.z;
      r(i) = s.radius;
      const double mass = model.particle_materials[s.material].density * 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
      im(i) = 1.0 / mass;
      ii(i) = 1.0 / (0.4 * mass * s.radius * s.radius);  // solid sphere, I = 2/5 m R^2
      mat(i) = s.material;
      sp(i) = s.species;
      id(i) = i;
      r_max = std::max(r_max, s.radius);
    }
    Kokkos::deep_copy(p_.x, x);
    Kokkos::deep_copy(p_.v, v);
    Kokkos::deep_copy(p_.w, w);
    Kokkos::deep_copy(p_.radius, r);
    Kokkos::deep_copy(p_.inv_mass, im);
    Kokkos::deep_copy(p_.inv_inertia, ii);
    Kokkos::deep_copy(p_.material, mat);
    Kokkos::deep_copy(p_.species, sp);
    Kokkos::deep_copy(p_.id, id);
    list_.skin = model.skin > 0.0 ? model.skin : 0.4 * r_max;  // 0.2 diameters: measured best of 0.1, 0.2, 0.3 d
    cell_size_ = std::max(2.0 * r_max + list_.skin, 1e-12);
  }

  // Material pair tables.
  const int nm = static_cast<int>(model.particle_materials.size());
  const int nwm = static_cast<int>(model.wall_materials.size());
  pairs_.materials = nm;
  pairs_.params = detail::pair_table<Space>("tumble::Contacts::pair_table", model.particle_materials,
                                            model.particle_materials, model.particle_particle);
  wall_contacts_.wall_materials = nwm;
  wall_contacts_.params = detail::pair_table<Space>("tumble::Walls::pair_table", model.particle_materials,
                                                    model.wall_materials, model.particle_wall);

  // Walls: grids concatenated into one array each for values and gradients.
  walls_.count = static_cast<int>(model.walls.size());
  walls_.specs = Kokkos::View<WallSpec*, Space>("tumble::Walls::specs", std::max(1, walls_.count));
  std::size_t nodes = 0;
  for (const auto& w : model.walls) nodes += w.phi.size();
  walls_.phi = Kokkos::View<double*, Space>("tumble::Walls::phi", std::max<std::size_t>(1, nodes));
  walls_.grad = Kokkos::View<double*, Space>("tumble::Walls::grad", std::max<std::size_t>(1, 3 * nodes));
  {
    auto specs = Kokkos::create_mirror_view(walls_.specs);
    auto phi = Kokkos::create_mirror_view(walls_.phi);
    auto grad = Kokkos::create_mirror_view(walls_.grad);
    std::size_t at = 0;
    for (int k = 0; k < walls_.count; ++k) {
      WallSpec s = model.walls[k].spec;
      if (s.material < 0 || s.material >= nwm) throw InputError("wall '" + model.walls[k].name + "': unknown material");
      if (s.kind == WallKind::grid) {
        const auto& w = model.walls[k];
        if (w.grad.size() != 3 * w.phi.size()) throw InputError("wall '" + w.name + "': grid gradient size mismatch");
        s.phi_offset = static_cast<long>(at);
        s.grad_offset = static_cast<long>(3 * at);
        std::copy(w.phi.begin(), w.phi.end(), phi.data() + at);
        std::copy(w.grad.begin(), w.grad.end(), grad.data() + 3 * at);
        at += w.phi.size();
      }
      specs(k) = s;
    }
    Kokkos::deep_copy(walls_.specs, specs);
    Kokkos::deep_copy(walls_.phi, phi);
    Kokkos::deep_copy(walls_.grad, grad);
  }
  wall_contacts_.history =
      Kokkos::View<double* [3], Space>("tumble::Walls::history", std::max<std::size_t>(1, std::size_t(n) * walls_.count));
  wall_contacts_.escape = Kokkos::View<long long, Space>("tumble::Walls::escape");
  wall_contacts_.reset_escape();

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
    spatial_order(grid_, p_.n, order_);
    permute_particles(p_, order_);
    permute_wall_history(wall_contacts_, walls_.count, order_);
    grid_.bin(p_, cell_size_);
    ++counters_.reorders;
  }
  list_.build(p_, grid_, model_.accumulation);
  ++counters_.list_builds;
}

template <class Space>
void Simulation<Space>::rebuild_now(bool reorder) {
  rebuild(reorder);
}

template <class Space>
void Simulation<Space>::compute_forces() {
  compute_pair_forces(p_, list_, pairs_, model_.gravity, model_.dt, model_.accumulation);
  compute_wall_forces(p_, walls_, wall_contacts_, motion_at(time_), model_.dt);
}

template <class Space>
void Simulation<Space>::run_steps(long count) {
  const double dt = model_.dt;
  for (long s = 0; s < count; ++s) {
    kick(p_, 0.5 * dt);
    drift(p_, dt);
    time_ += dt;
    if (list_.needs_rebuild(p_)) {
      const bool reorder = model_.reorder_every > 0 && (list_.builds % model_.reorder_every) == 0;
      rebuild(reorder);
    }
    compute_forces();
    kick(p_, 0.5 * dt);
    ++counters_.steps;
    if (model_.check_every > 0 && counters_.steps % model_.check_every == 0) check_health();
  }
}

template <class Space>
void Simulation<Space>::check_health() const {
  long long escape = WallContacts<Space>::no_escape;
  Kokkos::deep_copy(escape, wall_contacts_.escape);
  const auto x = p_.x;
  const auto v = p_.v;
  const auto w = p_.w;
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
  const auto xs = detail::vectors_to_host(p_.x, p_.n);
  auto describe = [&](int i) {
    std::ostringstream s;
    s << "particle id " << ids[i] << " at (" << xs[3 * i] << ", " << xs[3 * i + 1] << ", " << xs[3 * i + 2]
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
  HostParticles h;
  h.n = p_.n;
  h.x = detail::vectors_to_host(p_.x, p_.n);
  h.v = detail::vectors_to_host(p_.v, p_.n);
  h.w = detail::vectors_to_host(p_.w, p_.n);
  h.force = detail::vectors_to_host(p_.force, p_.n);
  h.torque = detail::vectors_to_host(p_.torque, p_.n);
  h.radius = detail::to_host_vector<double>(p_.radius, p_.n);
  h.material = detail::to_host_vector<int>(p_.material, p_.n);
  h.species = detail::to_host_vector<int>(p_.species, p_.n);
  h.id = detail::to_host_vector<std::int64_t>(p_.id, p_.n);
  return h;
}

template <class Space>
SimulationCheckpoint Simulation<Space>::checkpoint() const {
  SimulationCheckpoint c;
  c.particles = download();
  c.rolling = detail::to_host_vector<double>(p_.rolling, p_.n);
  c.inv_mass = detail::to_host_vector<double>(p_.inv_mass, p_.n);
  c.inv_inertia = detail::to_host_vector<double>(p_.inv_inertia, p_.n);
  c.list_offsets = detail::to_host_vector<int>(list_.offsets, p_.n + 1);
  c.list_partners = detail::to_host_vector<int>(list_.partners, list_.entries);
  c.list_history = detail::vectors_to_host(list_.history, list_.entries);
  c.x_at_build = detail::vectors_to_host(list_.x_at_build, p_.n);
  c.wall_history = detail::vectors_to_host(wall_contacts_.history, p_.n * walls_.count);
  c.time = time_;
  c.step = counters_.steps;
  c.list_builds = list_.builds;
  return c;
}

template <class Space>
void Simulation<Space>::restore(const SimulationCheckpoint& c) {
  const int n = c.particles.n;
  if (n != p_.n) throw InputError("checkpoint holds " + std::to_string(n) + " particles, the case " + std::to_string(p_.n));
  detail::vectors_from_host(p_.x, c.particles.x, n);
  detail::vectors_from_host(p_.v, c.particles.v, n);
  detail::vectors_from_host(p_.w, c.particles.w, n);
  detail::vectors_from_host(p_.force, c.particles.force, n);
  detail::vectors_from_host(p_.torque, c.particles.torque, n);
  detail::from_host_vector(p_.radius, c.particles.radius);
  detail::from_host_vector(p_.material, c.particles.material);
  detail::from_host_vector(p_.species, c.particles.species);
  detail::from_host_vector(p_.id, c.particles.id);
  detail::from_host_vector(p_.rolling, c.rolling);
  detail::from_host_vector(p_.inv_mass, c.inv_mass);
  detail::from_host_vector(p_.inv_inertia, c.inv_inertia);
  const int entries = static_cast<int>(c.list_partners.size());
  list_.offsets = Kokkos::View<int*, Space>("tumble::NeighbourList::offsets", n + 1);
  list_.partners = Kokkos::View<int*, Space>("tumble::NeighbourList::partners", std::max(1, entries));
  list_.history = Kokkos::View<double* [3], Space>("tumble::NeighbourList::history", std::max(1, entries));
  list_.x_at_build = Kokkos::View<double* [3], Space>("tumble::NeighbourList::x_at_build", n);
  detail::from_host_vector(list_.offsets, c.list_offsets);
  detail::from_host_vector(list_.partners, c.list_partners);
  detail::vectors_from_host(list_.history, c.list_history, entries);
  detail::vectors_from_host(list_.x_at_build, c.x_at_build, n);
  list_.entries = entries;
  list_.builds = c.list_builds;
  detail::vectors_from_host(wall_contacts_.history, c.wall_history, n * walls_.count);
  time_ = c.time;
  counters_.steps = c.step;
}

template <class Space>
void Simulation<Space>::scale_velocities(double factor) {
  const auto v = p_.v;
  const auto w = p_.w;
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
  Kokkos::View<int*, Space> by_id("tumble::Simulation::species_of_id", p_.n);
  detail::from_host_vector(by_id, species_of_id);
  const auto id = p_.id;
  const auto sp = p_.species;
  Kokkos::parallel_for(
      "tumble::Simulation::set_species", Kokkos::RangePolicy<Space>(0, p_.n),
      KOKKOS_LAMBDA(int i) { sp(i) = by_id(id(i)); });
}

template <class Space>
typename Simulation<Space>::ForceTimes Simulation<Space>::profile_forces(int repeats) {
  Kokkos::View<double* [3], Space> pair_history("tumble::profile::pair_history", list_.history.extent(0));
  Kokkos::View<double* [3], Space> wall_history("tumble::profile::wall_history", wall_contacts_.history.extent(0));
  Kokkos::deep_copy(pair_history, list_.history);
  Kokkos::deep_copy(wall_history, wall_contacts_.history);
  const BodyMotion motion = motion_at(time_);
  Kokkos::fence();
  Kokkos::Timer timer;
  for (int r = 0; r < repeats; ++r) compute_pair_forces(p_, list_, pairs_, model_.gravity, model_.dt, model_.accumulation);
  Kokkos::fence();
  ForceTimes t{timer.seconds() / repeats, 0.0, 0.0};
  timer.reset();
  for (int r = 0; r < repeats; ++r) compute_wall_forces(p_, walls_, wall_contacts_, motion, model_.dt);
  Kokkos::fence();
  t.wall_seconds = timer.seconds() / repeats;
  Kokkos::deep_copy(list_.history, pair_history);
  Kokkos::deep_copy(wall_contacts_.history, wall_history);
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
    for (int e = off[i]; e < off[i + 1]; ++e) pairs.push_back({ids[i], ids[part[e]]});
  return pairs;
}

template <class Space>
double Simulation<Space>::kinetic_energy() const {
  const auto v = p_.v;
  const auto w = p_.w;
  const auto im = p_.inv_mass;
  const auto ii = p_.inv_inertia;
  double e = 0.0;
  Kokkos::parallel_reduce(
      "tumble::Simulation::kinetic_energy", Kokkos::RangePolicy<Space>(0, p_.n),
      KOKKOS_LAMBDA(int i, double& sum) {
        const double v2 = v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1) + v(i, 2) * v(i, 2);
        const double w2 = w(i, 0) * w(i, 0) + w(i, 1) * w(i, 1) + w(i, 2) * w(i, 2);
        sum += 0.5 * v2 / im(i) + 0.5 * w2 / ii(i);
      },
      e);
  return e;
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
          const Vec3 d = load3(p.x, j) - load3(p.x, i);
          const double o = p.radius(i) + p.radius(j) - norm(d);
          if (o > mx) mx = o;
        }
      },
      Kokkos::Max<double>(m));
  return m;
}

template <class Space>
std::size_t Simulation<Space>::device_bytes() const {
  return p_.bytes() + list_.bytes() + walls_.phi.extent(0) * 4 * sizeof(double) +
         wall_contacts_.history.extent(0) * 3 * sizeof(double) +
         (grid_.cell_start.extent(0) + 2 * grid_.cell_of.extent(0)) * sizeof(int);
}

}  // namespace tumble

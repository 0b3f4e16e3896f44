#include "config/model_builder.hpp"

#include <algorithm>
#include <limits>
#include <set>

#include "config/case_reader.hpp"
#include "config/placement_checks.hpp"
#include "laws/contact_law_names.hpp"
#include "core/error.hpp"

namespace tumble::config {
namespace {

struct UsedMaterial {
  int index;
  double min_radius;
};

// Each particle material with the smallest radius it comes in: the
// smallest particle of the softest material sets the shortest times.
std::vector<UsedMaterial> particle_materials_in_use(const CaseConfig& c) {
  std::vector<UsedMaterial> used;
  auto add = [&](int m, double r) {
    for (auto& u : used)
      if (u.index == m) {
        u.min_radius = std::min(u.min_radius, r);
        return;
      }
    used.push_back({m, r});
  };
  if (c.is_blender()) {
    const auto& b = *c.blender;
    add(b.particle_material_index, 0.5 * b.diameter * (1.0 - b.polydispersity));
  }
  for (const auto& p : c.particles) add(p.material, p.radius);
  return used;
}

std::set<int> wall_materials_in_use(const CaseConfig& c) {
  std::set<int> used;
  if (c.is_blender()) used.insert(c.blender->wall_material_index);
  for (const auto& w : c.walls) used.insert(w.spec.material);
  return used;
}

}  // namespace

laws::TimeStepLimits case_time_step_limits(const CaseConfig& c) {
  const double inf = std::numeric_limits<double>::infinity();
  laws::TimeStepLimits out{inf, inf, inf, inf, inf};
  const auto walls = wall_materials_in_use(c);
  const laws::ContactLaw law = c.particle_particle.resolved.law;
  for (const UsedMaterial& u : particle_materials_in_use(c)) {
    const laws::Material& m = c.materials[static_cast<std::size_t>(u.index)].m;
    const laws::TimeStepLimits l =
        laws::time_step_limits(u.min_radius, m.density, m.youngs_modulus, m.poisson_ratio, c.characteristic_speed);
    out.rayleigh = std::min(out.rayleigh, l.rayleigh);
    const double mass = m.density * 4.0 / 3.0 * M_PI * u.min_radius * u.min_radius * u.min_radius;
    if (law == laws::ContactLaw::linear_spring_dashpot) {
      // The linear law's contact time does not depend on the speed or the
      // moduli: the shortest is that of the lightest pair, two of the
      // smallest particles (m* = m / 2; against a wall m* = m).
      out.hertz = std::min(out.hertz, laws::linear_contact_time(0.5 * mass, c.particle_particle.resolved.k_n));
      continue;
    }
    out.hertz = std::min(out.hertz, l.hertz);
    // Against a wall R* = R and m* = m (SPEC.md section 1); a stiff wall
    // makes this contact shorter than the particle-particle one.
    for (int w : walls) {
      const laws::Material& wm = c.materials[static_cast<std::size_t>(w)].m;
      const double y_star = laws::mix(m, wm, laws::Interaction{}).y_star;
      out.hertz = std::min(out.hertz, laws::hertz_contact_time(u.min_radius, mass, y_star, c.characteristic_speed));
    }
  }
  return laws::limits_from_times(out.rayleigh, out.hertz, case_damping(c), laws::normal_law_of(law));
}

std::vector<double> case_damping(const CaseConfig& c) {
  std::vector<double> out{c.particle_particle.resolved.c_n, c.particle_wall.resolved.c_n};
  for (const MaterialPairContact& p : material_pair_contacts(c)) {
    out.push_back(p.particle_particle.c_n);
    out.push_back(p.particle_wall.c_n);
  }
  return out;
}

std::vector<MaterialPairContact> material_pair_contacts(const CaseConfig& c) {
  std::vector<MaterialPairContact> out;
  for (const PairContactConfig& pc : c.pair_contacts) out.push_back(pc.resolved);
  return out;
}

std::string case_time_step_warning(const CaseConfig& c) {
  if (!c.time_step) return {};
  const std::string w = laws::restitution_warning(*c.time_step, case_time_step_limits(c), case_damping(c));
  return w.empty() ? w : c.sources("simulation.time_step") + ": " + w;
}

Model common_model(const CaseConfig& c) {
  Model m;
  for (const auto& mat : c.materials) m.particle_materials.push_back(mat.m);
  m.wall_materials = m.particle_materials;  // one table, so wall indices are the same names
  m.particle_particle = c.particle_particle.resolved;
  m.particle_wall = c.particle_wall.resolved;
  m.material_pairs = material_pair_contacts(c);
  m.gravity = c.gravity;
  m.accumulation = c.accumulation;
  m.check_every = c.check_every;
  m.reorder_every = c.reorder_every;
  m.pair_list = c.pair_list;
  return m;
}

Model build_explicit_model(const CaseConfig& c) {
  if (c.is_blender())
    throw InputError(c.path + ": a [blender] case is set up by the blender commands, not as an explicit case");
  if (c.particles.empty()) throw InputError(c.path + ": the case has no [[particle]] entries");

  Model m = common_model(c);
  m.particles = c.particles;
  m.walls = c.walls;
  // The trajectory's overlap column and contacts.csv come from the log.
  m.record_contacts = c.write_contacts || !c.trajectory_ids.empty();
  double r_max = 0.0;
  for (const auto& p : c.particles) r_max = std::max(r_max, p.radius);
  m.skin = c.skin > 0.0 ? c.skin : 0.4 * r_max;  // 0.2 diameters, as documented and as Simulation's default

  const laws::TimeStepLimits limits = case_time_step_limits(c);
  if (c.time_step) {
    const std::string problem = laws::check_time_step(*c.time_step, limits);
    if (!problem.empty())
      throw InputError(c.sources("simulation.time_step") + " = " + format_number(*c.time_step) + ": " + problem +
                       " (limits for the smallest particle of each material at characteristic_speed " +
                       format_number(c.characteristic_speed) + " m/s)");
    m.dt = *c.time_step;
  } else {
    m.dt = limits.recommended;
  }
  check_placement(c);
  return m;
}

}  // namespace tumble::config

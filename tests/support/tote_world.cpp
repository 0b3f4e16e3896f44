// tests/support/tote_world: see tote_world.hpp. Host only (Eigen, geometry).
#include "support/tote_world.hpp"

#include "app/blender_setup.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>

#include "geometry/baffle.hpp"
#include "geometry/sdf_grid.hpp"
#include "geometry/solid.hpp"
#include "geometry/tote_blender.hpp"
#include "laws/restitution.hpp"
#include "laws/time_step.hpp"

namespace tumble::test {
namespace {

const geometry::ToteParams tote{};  // the assumed 14-L defaults

geometry::BaffleParams baffle_params() {
  geometry::BaffleParams b = geometry::default_baffle_for(tote);
  b.blade_length = 0.16;  // as cases/tote_small.toml
  return b;
}

const geometry::SolidPtr& vessel_solid() {
  static const geometry::SolidPtr s = geometry::make_tote_walls(tote);
  return s;
}
const geometry::SolidPtr& baffle_solid() {
  static const geometry::SolidPtr s = geometry::make_baffle(baffle_params());
  return s;
}

// Voxelised once per (solid, spacing, margin) in the process: both backends
// share them.
const geometry::SdfGrid& grid_of(bool baffle, double spacing, double margin) {
  static std::map<std::pair<bool, double>, geometry::SdfGrid> cache;
  auto at = cache.find({baffle, spacing});
  if (at == cache.end()) {
    geometry::SdfGrid g = baffle ? geometry::voxelise(*baffle_solid(), geometry::baffle_bounds(baffle_params()), spacing, margin)
                                 : geometry::voxelise(*vessel_solid(), geometry::tote_bounds(tote), spacing, margin);
    at = cache.emplace(std::make_pair(baffle, spacing), std::move(g)).first;
  }
  return at->second;
}


}  // namespace

ToteWorld tote_world(int count, double diameter, bool baffle, double rpm, double spacing) {
  const laws::Material glass{2500.0, 2.16e6, 0.30};
  ToteWorld world{};
  Model& m = world.model;
  m.particle_materials = {glass};
  m.wall_materials = {glass};
  const double c = laws::damping_from_restitution(0.9);
  m.particle_particle = {0.3, 0.01, c, c};
  m.particle_wall = m.particle_particle;
  m.dt = laws::time_step_limits(0.5 * diameter, glass.density, glass.youngs_modulus, glass.poisson_ratio, 2.0).recommended;
  // Margins as the blender set-up uses (app/blender_setup.cpp): 5 cells
  // round the vessel; round the baffle, farther than any contact reaches.
  m.walls = {app::rotating_grid_wall(grid_of(false, spacing, 5 * spacing), "vessel", 0, true)};
  if (baffle) m.walls.push_back(app::rotating_grid_wall(grid_of(true, spacing, 2.0 * diameter + 3 * spacing), "baffle", 0, false));

  const double pi = std::acos(-1.0), offset = 30.0 * pi / 180.0;
  m.rotation.enabled = false;
  m.rotation.axis = {std::cos(offset), std::sin(offset), 0.0};
  m.rotation.centre = {0.0, 0.0, 0.5 * tote.bin_height};
  m.rotation.omega = 2.0 * pi * rpm / 60.0;
  m.rotation.ramp_time = 0.2;
  world.revolution_time = 60.0 / rpm;

  // Lattice sites with the centre at least 0.6 d from every wall, lowest
  // first, jittered by +-0.05 d.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> jitter(-0.05 * diameter, 0.05 * diameter);
  const double pitch = 1.12 * diameter, h = 0.5 * tote.bin_width;
  std::vector<Vec3> sites;
  for (double z = -tote.hopper_height; z < tote.bin_height; z += pitch)
    for (double y = -h; y < h; y += pitch)
      for (double x = -h; x < h; x += pitch) sites.push_back({x, y, z});
  const auto clear = exact_clearance(sites, baffle);
  std::vector<Vec3> free;
  for (std::size_t i = 0; i < sites.size(); ++i)
    if (clear[i].vessel > 0.6 * diameter && clear[i].baffle > 0.6 * diameter) free.push_back(sites[i]);
  std::stable_sort(free.begin(), free.end(), [](const Vec3& a, const Vec3& b) { return a.z < b.z; });
  free.resize(std::min<std::size_t>(free.size(), static_cast<std::size_t>(count)));
  for (const Vec3& s : free) {
    ParticleSpec p;
    p.x = {s.x + jitter(rng), s.y + jitter(rng), s.z};
    p.radius = 0.5 * diameter;
    m.particles.push_back(p);
  }
  return world;
}

std::vector<Clearance> exact_clearance(const std::vector<Vec3>& body_points, bool baffle) {
  std::vector<Clearance> out(body_points.size());
  for (std::size_t i = 0; i < body_points.size(); ++i) {
    const Eigen::Vector3d p(body_points[i].x, body_points[i].y, body_points[i].z);
    out[i].vessel = vessel_solid()->distance(p);
    out[i].baffle = baffle ? baffle_solid()->distance(p) : 1e3;
  }
  return out;
}

}  // namespace tumble::test

namespace tumble::test {

geometry::BaffleParams baffle_with(int blades) {
  geometry::BaffleParams p = geometry::default_baffle_for(tote);
  p.n_blades = blades;
  return p;
}

std::vector<WallInput> baffle_solid_walls(int blades) { return app::baffle_solid_walls(baffle_with(blades), 0); }

std::vector<PartDistance> baffle_part_distances(Vec3 x, int blades) {
  const geometry::BaffleParams p = baffle_with(blades);
  const Eigen::Vector3d a = p.shaft_axis.normalized();
  std::vector<geometry::SolidPtr> parts;
  for (const Eigen::Vector3d& dir : geometry::blade_directions(p))
    parts.push_back(geometry::make_plate(p.shaft_centre + p.blade_offset * a + 0.5 * p.blade_width * dir, a.cross(dir),
                                         a, 0.5 * p.blade_length, 0.5 * p.blade_width, p.blade_thickness));
  parts.push_back(geometry::make_cylinder(p.shaft_centre, a, 0.5 * p.shaft_diameter, p.shaft_length));
  const Eigen::Vector3d e(x.x, x.y, x.z);
  std::vector<PartDistance> out;
  for (const auto& part : parts) {
    const Eigen::Vector3d g = geometry::numerical_gradient(*part, e, 1e-7).normalized();
    out.push_back({part->distance(e), Vec3{g.x(), g.y(), g.z()}});
  }
  return out;
}

std::vector<WallInput> tote_plane_walls() {
  std::vector<WallInput> walls;
  int face = 0;
  for (const geometry::FacePlane& f : geometry::tote_face_planes(tote))
    walls.push_back(app::rotating_plane_wall(f, "vessel face " + std::to_string(face++), 0));
  return walls;
}

ToteSize tote_size() {
  return {0.5 * tote.bin_width, tote.bin_height, tote.hopper_height, 0.5 * tote.outlet_width};
}

}  // namespace tumble::test

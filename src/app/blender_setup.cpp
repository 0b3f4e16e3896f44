// app/blender_setup: a blender case turned into a Model on the host (see the
// header): grids, walls, filling, time step, rotation, loading profiles.
#include "app/blender_setup.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <numeric>
#include <random>

#include "app/interrupt.hpp"
#include "app/memory_check.hpp"
#include "config/case_reader.hpp"
#include "config/model_builder.hpp"
#include "core/error.hpp"
#include "geometry/baffle.hpp"
#include "geometry/body_clearance.hpp"
#include "geometry/canonical_text.hpp"
#include "geometry/grid_cache.hpp"
#include "geometry/material_volume.hpp"
#include "geometry/mesh_solid.hpp"
#include "geometry/sdf_grid.hpp"
#include "geometry/tote_blender.hpp"
#include "geometry/vessel.hpp"
#include "laws/time_step.hpp"

namespace tumble::app {
namespace {

double grid_spacing(const config::CaseConfig& c) {
  const auto& b = *c.blender;
  const double r_min = 0.5 * b.diameter * (1.0 - b.polydispersity);
  return b.grid_spacing > 0 ? b.grid_spacing : 0.5 * r_min;
}

Vec3 rotation_axis(const config::BlenderConfig& b) {
  const double a = b.axis_offset_deg * M_PI / 180.0;
  return Vec3{std::cos(a), std::sin(a), 0.0};
}

std::string format_mm(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g mm", metres * 1e3);
  return text;
}

// Host bytes of a grid over `region` grown by `margin` (as voxelise lays
// it out): phi and its gradient in double, 32 bytes per node.
double grid_host_bytes(const geometry::BoundingBox& region, double h, double margin) {
  double nodes = 1.0;
  for (int a = 0; a < 3; ++a) nodes *= std::ceil((region.hi[a] - region.lo[a] + 2.0 * margin) / h) + 2.0;
  return 32.0 * nodes;
}

std::string mm_point(const Eigen::Vector3d& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.4g, %.4g, %.4g) mm", p.x() * 1e3, p.y() * 1e3, p.z() * 1e3);
  return text;
}

// Each [[body]] against the vessel's walls (geometry/body_clearance). A body
// fixed in the lab frame sees the walls turn round it: its surface, sampled
// at s = min(grid spacing, largest bead radius) and turned through a whole
// revolution in steps of at most s at every point, must keep a bead radius
// from them, or the walls would sweep through it and the beads between.
// A turning body is checked at angle 0 only (it keeps its place in the
// vessel) and only for reaching the free volume: it may be fixed into the
// walls, as a baffle's shaft is into the tote's.
void check_body_clearance(const config::CaseConfig& c, const geometry::SdfGrid& vessel) {
  const auto& b = *c.blender;
  const double r_max = 0.5 * b.diameter * (1.0 + b.polydispersity);
  const double step = std::min(grid_spacing(c), r_max);
  const Vec3 a = rotation_axis(b);
  const Eigen::Vector3d axis(a.x, a.y, a.z), centre(0.0, 0.0, b.axis_z());
  for (std::size_t k = 0; k < b.bodies.size(); ++k) {
    const config::MeshBodyConfig& body = b.bodies[k];
    const std::string where = body.where + " mesh (\"" + body.name + "\", " +
                              (body.rotating ? "turning with the vessel" : "fixed in the lab frame: rotating = false") + ")";
    const std::vector<Eigen::Vector3d> points = geometry::surface_samples(*body.mesh.mesh, step);
    const geometry::Clearance found = geometry::vessel_clearance(vessel, points, axis, centre, step, !body.rotating);
    if (body.rotating) {
      const geometry::ClearanceSample& s = found.greatest;
      if (s.phi <= 0.0)
        throw InputError(where + ": no point of the body lies in the vessel's free volume (of " +
                         std::to_string(found.samples) + " points on its surface, the freest, " + mm_point(s.point) +
                         ", is " + format_mm(-s.phi) + " inside the walls" + (s.in_grid ? "" : " or beyond them") +
                         "): the body is in the walls or outside the vessel. Check scale (the file's unit in m), "
                         "translation and rotation_deg");
      continue;
    }
    const geometry::ClearanceSample& s = found.least;
    if (s.phi >= r_max) continue;
    // Beyond the vessel's grid the depth is only estimated (body_clearance: the
    // nearest box point's distance less the way to the box).
    const std::string depth = !s.in_grid   ? "lies outside the vessel's grid, about " + format_mm(-s.phi) + " into the walls"
                              : s.phi < 0.0 ? "lies " + format_mm(-s.phi) + " into the walls"
                                            : "comes within " + format_mm(s.phi) + " of the walls";
    char angle[32];
    std::snprintf(angle, sizeof angle, "%.1f deg", s.angle * 180.0 / M_PI);
    throw InputError(where + ": the turning vessel's walls pass through the body: when the vessel has turned " +
                     angle + " about its axis, the body's point " + mm_point(s.point) + " (lab frame; " +
                     mm_point(s.in_vessel) + " in the vessel frame) " + depth +
                     ", and a fixed body must keep at least the largest bead radius (" + format_mm(r_max) +
                     ") clear of the walls all round the turn. Move it towards the axis (translation), make it "
                     "smaller (scale), or let it turn with the vessel (rotating = true)");
  }
}

}  // namespace

double material_volume(const VesselGrids& g) {
  if (g.bodies.empty()) return g.has_baffle ? geometry::solid_volume(g.baffle) : 0.0;
  std::vector<const geometry::SdfGrid*> solids;
  if (g.has_baffle) solids.push_back(&g.baffle);
  for (const geometry::SdfGrid& body : g.bodies) solids.push_back(&body);
  return geometry::volume_taken(g.vessel, solids);
}

VesselGrids make_vessel_grids(const config::CaseConfig& c) {
  const auto& b = *c.blender;
  const double h = grid_spacing(c);
  // The baffle's and the bodies' grids cover them and the particles near
  // them; outside it they are farther than the margin, so no contact is missed.
  const double margin = 2.0 * b.diameter * (1.0 + b.polydispersity) + 3 * h;
  {
    double bytes = grid_host_bytes(geometry::vessel_bounds(b.vessel), h, 5 * h);
    // A mesh enclosing the walls' material: its node classes (1 B), the
    // distance transform (8 B) and the walk's stack (8 B, at worst) a node too.
    const auto* mesh = std::get_if<geometry::MeshVesselParams>(&b.vessel);
    if (mesh && mesh->walls_inside) bytes *= 1.0 + 17.0 / 32.0;
    if (b.baffle_enabled) bytes += grid_host_bytes(geometry::baffle_bounds(b.baffle), h, margin);
    for (const config::MeshBodyConfig& body : b.bodies) bytes += grid_host_bytes(body.mesh.report.bounds, h, margin);
    require_memory(bytes, c.sources("grid.spacing") + ": the signed-distance grids at " + format_mm(h),
                   "use a coarser grid.spacing");
  }
  VesselGrids out;
  // The tote walls and the baffle are separate walls, each with its own
  // contact: a particle in the gap between a blade end and a wall touches both.
  const auto note = [&](const char* what, const geometry::CachedGrid& g) {
    if (!g.rejected.empty()) out.cache_notes.push_back(std::string(what) + " grid: cache file not used (" + g.rejected + ")");
    const std::string size = format_number("%.1f", geometry::memory_bytes(g.grid) / 1048576.0) + " MiB in memory";
    if (!g.not_saved.empty())
      out.cache_notes.push_back(std::string(what) + " grid: built (" + size + "), not saved to the cache: " + g.not_saved);
    else
      out.cache_notes.push_back(std::string(what) + " grid: " + (g.built ? "built and saved to " : "read from ") + g.path +
                                " (" + size + ")");
  };
  geometry::CachedGrid vessel =
      geometry::load_or_build_cached(b.grid_cache, "vessel\n" + geometry::canonical_text(b.vessel), h, [&] {
        // A mesh enclosing the walls' material names its key in its errors
        // (no cavity, several cavities), which the grid finds.
        try {
          return geometry::voxelise_vessel(b.vessel, h);
        } catch (const InputError& e) {
          const std::string what = e.what();
          if (what.rfind("geometry: mesh vessel: ", 0) != 0) throw;
          throw InputError(c.sources("vessel.inside") + " = \"walls\": " + what.substr(23));
        }
      });
  note("vessel", vessel);
  out.vessel = std::move(vessel.grid);
  check_body_clearance(c, out.vessel);
  out.has_baffle = b.baffle_enabled;
  std::optional<geometry::BaffleParams> baffle;
  if (b.baffle_enabled) {
    baffle = b.baffle;
    const geometry::SolidPtr solid = geometry::make_baffle(b.baffle);
    geometry::CachedGrid grid =
        geometry::load_or_build_cached(b.grid_cache, "baffle\n" + geometry::canonical_text(b.baffle), h, [&] {
          return geometry::voxelise(*solid, geometry::baffle_bounds(b.baffle), h, margin);
        });
    note("baffle", grid);
    out.baffle = std::move(grid.grid);
  }
  // Each [[body]]'s grid is keyed by its file's content and placement, so an
  // edited mesh is never matched with a stale grid. The mesh encloses the
  // body's material: its solid is negative inside, as a wall's must be.
  for (const config::MeshBodyConfig& body : b.bodies) {
    const geometry::VesselParams as_vessel = body.mesh;  // reuses the mesh vessel's canonical text
    geometry::CachedGrid grid =
        geometry::load_or_build_cached(b.grid_cache, "body\n" + geometry::canonical_text(as_vessel), h, [&] {
          return geometry::voxelise(*geometry::make_mesh_solid(*body.mesh.mesh), body.mesh.report.bounds, h, margin);
        });
    note(body.name.c_str(), grid);
    out.bodies.push_back(std::move(grid.grid));
  }
  // The baffle exists only in the Gallay tote (config refuses it elsewhere).
  out.closed_form_volume = b.tote() ? geometry::vessel_volume_closed_form(*b.tote(), baffle)
                                    : geometry::vessel_volume_closed_form(b.vessel);
  // A body's own closed form is its mesh's enclosed volume: bodies that
  // overlap each other or the walls are counted whole here, unlike in the
  // grid's free volume (material_volume), which counts their union in the
  // free volume.
  for (const config::MeshBodyConfig& body : b.bodies) out.closed_form_volume -= std::abs(body.mesh.report.signed_volume);
  return out;
}

namespace {

// The vessel (and baffle) grids as rotating walls, with the volumes they give.
void add_vessel_walls(const config::CaseConfig& c, BlenderWorld& world, std::vector<std::string>& log,
                      const VesselGrids& grids) {
  const int wall_material = c.blender->wall_material_index;  // resolved by the case reader
  world.grid_spacing = grid_spacing(c);
  const std::vector<geometry::FacePlane> fixed_planes = geometry::vessel_fixed_planes(c.blender->vessel);
  world.free_volume = geometry::free_volume(grids.vessel, fixed_planes) - material_volume(grids);
  world.closed_form_volume = grids.closed_form_volume;
  world.grid_bytes = geometry::memory_bytes(grids.vessel) + (grids.has_baffle ? geometry::memory_bytes(grids.baffle) : 0);
  for (const geometry::SdfGrid& g : grids.bodies) world.grid_bytes += geometry::memory_bytes(g);
  if (c.blender->vessel_walls == "planes") {
    // The grid still serves the filling, the free volume and the checks; the
    // contacts come from the exact face planes (every face a particle
    // touches, in edges and corners too).
    // Held in a named optional: a range-for over *temporary would iterate a
    // vector already destroyed (the temporary's life is not extended through
    // operator*).
    const auto faces = geometry::vessel_face_planes(c.blender->vessel);  // the reader allows planes only where they exist
    int face = 0;
    for (const geometry::FacePlane& f : *faces)
      world.model.walls.push_back(rotating_plane_wall(f, "vessel face " + std::to_string(face++), wall_material));
  } else {
    world.model.walls.push_back(rotating_grid_wall(grids.vessel, "vessel", wall_material, true));
  }
  // The drum's fixed end plates: planes at rest in the lab frame (velocity
  // zero, no drive torque), where the vessel's grid is open.
  for (std::size_t k = 0; k < fixed_planes.size(); ++k) {
    WallInput w = rotating_plane_wall(fixed_planes[k], k == 0 ? "end plate -x" : "end plate +x", wall_material);
    w.spec.rotating = false;
    world.model.walls.push_back(std::move(w));
  }
  if (grids.has_baffle && c.blender->baffle_walls == "solids") {
    // As for the planes: the grid still serves the filling, the free volume
    // and the checks; the contacts come from the exact solids.
    for (WallInput& w : baffle_solid_walls(c.blender->baffle, wall_material)) world.model.walls.push_back(std::move(w));
  } else if (grids.has_baffle) {
    world.model.walls.push_back(rotating_grid_wall(grids.baffle, "baffle", wall_material, false));
  }
  // A fixed body's grid is in the lab frame: it was placed in the body frame
  // at t = 0, when the two coincide, and a non-rotating wall samples its
  // grid at the lab position (walls/wall_forces.hpp).
  for (std::size_t k = 0; k < grids.bodies.size(); ++k) {
    const config::MeshBodyConfig& body = c.blender->bodies[k];
    WallInput w = rotating_grid_wall(grids.bodies[k], body.name.c_str(), body.material_index, false);
    w.spec.rotating = body.rotating;
    world.model.walls.push_back(std::move(w));
  }
  log.push_back("geometry: free volume " + std::to_string(world.free_volume * 1e3) + " L from the grid (closed form " +
                std::to_string(world.closed_form_volume * 1e3) + " L), spacing " +
                std::to_string(world.grid_spacing * 1e3) + " mm");
}

// Particle count: given, or a fill fraction of the free volume as a loose
// bed of the case's bulk solid fraction (fill.bed_solid_fraction).
long particle_count(const config::CaseConfig& c, double free_volume) {
  const auto& b = *c.blender;
  const double d = b.diameter, pd = b.polydispersity;
  const double mean_volume = M_PI / 6.0 * d * d * d * (1.0 + pd * pd);  // <d^3> of a uniform +-pd spread, to O(pd^2)
  long count = b.count ? *b.count : static_cast<long>(*b.fill_fraction * free_volume * b.bed_solid_fraction / mean_volume);
  if (count < 1) throw InputError(c.sources("fill.count") + " gives no particles");
  return count;
}

struct Site {
  double x, y, z;
};

// Simple-cubic lattice sites in the free volume, lowest first (z outermost),
// each at least 0.55 of the largest diameter (plus 2 % of the mean) from the
// vessel (its fixed end plates too), the baffle and the [[body]]s; the lowest `wanted` of them (fewer if fewer fit).
std::vector<Site> lattice_sites(const config::BlenderConfig& b, const VesselGrids& grids, long wanted) {
  const double d = b.diameter, d_max = d * (1.0 + b.polydispersity);
  const double pitch = 1.08 * d_max;
  const geometry::BoundingBox box = geometry::vessel_bounds(b.vessel);
  const std::vector<geometry::FacePlane> fixed_planes = geometry::vessel_fixed_planes(b.vessel);
  std::vector<Site> sites;
  for (double z = box.lo.z() + 0.5 * pitch; z < box.hi.z(); z += pitch)
    for (double y = box.lo.y() + 0.5 * pitch; y < box.hi.y(); y += pitch)
      for (double x = box.lo.x() + 0.5 * pitch; x < box.hi.x(); x += pitch) {
        const Vec3 p{x, y, z};
        const auto sv = geometry::sample_grid(grids.vessel.shape, grids.vessel.phi.data(), grids.vessel.grad.data(), p);
        if (!sv.inside || sv.phi < 0.55 * d_max + 0.02 * d) continue;
        const auto near_plane = [&](const geometry::FacePlane& f) {
          return (Eigen::Vector3d(x, y, z) - f.point).dot(f.normal) < 0.55 * d_max + 0.02 * d;
        };
        if (std::any_of(fixed_planes.begin(), fixed_planes.end(), near_plane)) continue;
        // The fill is laid at rest (t = 0), where fixed and turning bodies
        // are both where the case placed them.
        const auto too_near = [&](const geometry::SdfGrid& g) {
          const auto sb = geometry::sample_grid(g.shape, g.phi.data(), g.grad.data(), p);
          return sb.inside && sb.phi < 0.55 * d_max + 0.02 * d;
        };
        if (grids.has_baffle && too_near(grids.baffle)) continue;
        if (std::any_of(grids.bodies.begin(), grids.bodies.end(), too_near)) continue;
        sites.push_back({x, y, z});
        if (static_cast<long>(sites.size()) >= wanted) return sites;
      }
  return sites;
}

// Jittered lattice filled from the bottom; the bed then settles under gravity.
void fill(const config::CaseConfig& c, BlenderWorld& world, std::vector<std::string>& log, const VesselGrids& grids) {
  const auto& b = *c.blender;
  const long count = particle_count(c, world.free_volume);
  // About 1.5 kB per particle on the host: the specs, the engine's state,
  // neighbour list and histories on a CPU backend, and the copies a run
  // downloads for its outputs (benchmarks/RESULTS.md: 600-900 B of state).
  require_memory(1500.0 * static_cast<double>(count),
                 c.sources("fill.count") + ": " + std::to_string(count) + " particles",
                 "lower fill.count / fill.fill_fraction or make the particles larger");
  const double d = b.diameter, pd = b.polydispersity;
  std::mt19937_64 rng(b.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::vector<Site> sites = lattice_sites(b, grids, count);
  if (static_cast<long>(sites.size()) < count)
    throw InputError(c.sources("fill.count") + " asks for " + std::to_string(count) +
                     " particles but only " + std::to_string(sites.size()) +
                     " fit in the vessel as a loose lattice: lower fill.count / fill.fill_fraction (or the diameter)");
  std::uniform_real_distribution<double> spread(1.0 - pd, 1.0 + pd);
  for (long i = 0; i < count; ++i) {
    const Site& s = sites[i];
    ParticleSpec p;
    const double jitter = 0.03 * d;
    p.x = {s.x + jitter * unit(rng), s.y + jitter * unit(rng), s.z + jitter * unit(rng)};
    p.radius = 0.5 * d * (pd > 0 ? spread(rng) : 1.0);
    p.material = b.particle_material_index;  // resolved (and checked) by the case reader
    world.model.particles.push_back(p);
  }
  log.push_back("filling: " + std::to_string(count) + " particles of " + std::to_string(d * 1e3) + " mm (+-" +
                std::to_string(pd * 100) + " %)");
}

// Time step from the particle-particle and particle-wall contact times; the
// rotation, disabled until the bed has settled.
void set_time_step_and_rotation(const config::CaseConfig& c, BlenderWorld& world) {
  const auto& b = *c.blender;
  Model& m = world.model;
  const laws::TimeStepLimits limits = config::case_time_step_limits(c);
  m.dt = c.time_step ? *c.time_step : limits.recommended;
  const std::string problem = laws::check_time_step(m.dt, limits);
  if (!problem.empty()) throw InputError(c.sources("simulation.time_step") + ": " + problem);
  const double d_max = b.diameter * (1.0 + b.polydispersity);
  m.skin = c.skin > 0 ? c.skin : 0.2 * d_max;  // 0.2 diameters, as Simulation's default

  world.analysis = analysis_frame(c);
  m.rotation.enabled = false;
  m.rotation.axis = world.analysis.axis;
  m.rotation.centre = world.analysis.centre;
  m.rotation.omega = b.rpm * 2.0 * M_PI / 60.0;
  m.rotation.ramp_time = b.ramp_time;
  world.revolution_time = 60.0 / b.rpm;
}

}  // namespace

BlenderWorld make_blender_world(const config::CaseConfig& c, std::vector<std::string>& log) {
  if (!c.blender) throw InputError(c.path + ": not a blender case (no [blender] table)");
  BlenderWorld world;
  world.model = config::common_model(c);
  const VesselGrids grids = make_vessel_grids(c);
  log.insert(log.end(), grids.cache_notes.begin(), grids.cache_notes.end());
  add_vessel_walls(c, world, log, grids);
  fill(c, world, log, grids);
  set_time_step_and_rotation(c, world);
  const auto& b = *c.blender;
  std::string past;
  for (double r : b.pictures_at)
    if (r > b.revolutions * (1.0 + 1e-12)) past += (past.empty() ? "" : ", ") + config::format_number(r);
  if (!past.empty())
    log.push_back("note: analysis.pictures_at " + past + " lie past the end of the run (" +
                  config::format_number(b.revolutions) + " revolutions): no pictures there");
  return world;
}

std::vector<int> loading_species(const std::string& profile, const std::vector<std::array<double, 3>>& body, Vec3 axis,
                                 Vec3 centre, unsigned seed) {
  const std::size_t n = body.size();
  std::vector<int> species(n, 0);
  std::vector<double> key(n);
  // Horizontal direction perpendicular to the axis (front-back split).
  const Vec3 across = Vec3{-axis.y, axis.x, 0.0};
  const double across_norm = norm(across);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 r{body[i][0] - centre.x, body[i][1] - centre.y, body[i][2] - centre.z};
    if (profile == "axial") key[i] = dot(r, axis);
    else if (profile == "top-bottom") key[i] = r.z;
    else if (profile == "front-back") key[i] = across_norm > 0 ? dot(r, across) / across_norm : r.y;
    else if (profile == "random") key[i] = 0;
    else throw InputError("fill.loading = '" + profile + "': must be one of axial, top-bottom, front-back, random");
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (profile == "random") {
    std::mt19937_64 rng(seed);
    std::shuffle(order.begin(), order.end(), rng);
  } else {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  }
  // Species A (0): the lower half of the key (left / bottom / back), B (1) the rest.
  for (std::size_t k = n / 2; k < n; ++k) species[order[k]] = 1;
  return species;
}

std::vector<std::array<double, 3>> to_body_frame(const std::vector<double>& x, const Mat3& rotation, Vec3 centre) {
  const std::size_t n = x.size() / 3;
  std::vector<std::array<double, 3>> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 b = transpose_times(rotation, Vec3{x[3 * i], x[3 * i + 1], x[3 * i + 2]} - centre) + centre;
    out[i] = {b.x, b.y, b.z};
  }
  return out;
}

AnalysisFrame analysis_frame(const config::CaseConfig& c) {
  const auto& b = *c.blender;
  AnalysisFrame f;
  f.axis = rotation_axis(b);
  f.centre = Vec3{0.0, 0.0, b.axis_z()};
  f.cell_size = b.cell_size > 0 ? b.cell_size : 5.0 * b.diameter;
  f.min_particles = b.min_particles;
  const geometry::BoundingBox box = geometry::vessel_bounds(b.vessel);
  f.origin = {box.lo.x(), box.lo.y(), box.lo.z()};
  return f;
}

analysis::MixingSample mixing_sample(const std::vector<std::array<double, 3>>& body, const std::vector<int>& species,
                                     const AnalysisFrame& frame, double revolutions, double time) {
  const analysis::CellSpec cells{frame.cell_size, frame.min_particles};
  const std::array<double, 3> axis{frame.axis.x, frame.axis.y, frame.axis.z};
  const std::array<double, 3> centre{frame.centre.x, frame.centre.y, frame.centre.z};
  analysis::MixingSample s;
  s.revolutions = revolutions;
  s.time_s = time;
  s.full = analysis::lacey_3d(body, species, cells, frame.origin);
  s.axial = analysis::lacey_axial(body, species, axis, centre, cells);
  s.radial = analysis::lacey_radial(body, species, axis, centre, cells);
  return s;
}

WallInput rotating_plane_wall(const geometry::FacePlane& f, const std::string& name, int material) {
  WallInput w;
  w.name = name;
  w.spec.kind = WallKind::plane;
  w.spec.material = material;
  w.spec.rotating = true;
  w.spec.containment = true;  // behind any face = outside the vessel (the cavity is their intersection)
  w.spec.point = Vec3{f.point.x(), f.point.y(), f.point.z()};
  w.spec.normal = Vec3{f.normal.x(), f.normal.y(), f.normal.z()};
  return w;
}

std::vector<WallInput> baffle_solid_walls(const geometry::BaffleParams& b, int material) {
  auto vec = [](const Eigen::Vector3d& v) { return Vec3{v.x(), v.y(), v.z()}; };
  const Eigen::Vector3d axis = b.shaft_axis.normalized();
  const std::vector<Eigen::Vector3d> dirs = geometry::blade_directions(b);
  std::vector<WallInput> walls;
  auto solid = [&](std::string name, WallKind kind) {
    WallInput w;
    w.name = std::move(name);
    w.spec.kind = kind;
    w.spec.material = material;
    w.spec.rotating = true;
    w.spec.containment = false;
    return w;
  };
  // Each blade a plate from the shaft axis out to blade_width (its inner
  // part buried in the shaft, as in geometry::make_baffle).
  for (std::size_t k = 0; k < dirs.size(); ++k) {
    WallInput w = solid("baffle blade " + std::to_string(k), WallKind::box);
    w.spec.point = vec(b.shaft_centre + b.blade_offset * axis + 0.5 * b.blade_width * dirs[k]);
    w.spec.normal = vec(axis);
    w.spec.side = vec(dirs[k]);
    w.spec.half[0] = 0.5 * b.blade_length;
    w.spec.half[1] = 0.5 * b.blade_width;
    w.spec.half[2] = 0.5 * b.blade_thickness;
    w.spec.reach = std::sqrt(w.spec.half[0] * w.spec.half[0] + w.spec.half[1] * w.spec.half[1] +
                             w.spec.half[2] * w.spec.half[2]);  // the half diagonal
    walls.push_back(w);
  }
  WallInput shaft = solid("baffle shaft", WallKind::cylinder);
  shaft.spec.point = vec(b.shaft_centre);
  shaft.spec.normal = vec(axis);
  shaft.spec.side = vec(dirs.empty() ? axis.unitOrthogonal() : dirs[0]);
  shaft.spec.half[0] = 0.5 * b.shaft_diameter;
  shaft.spec.half[1] = 0.5 * b.shaft_length;
  shaft.spec.reach = std::hypot(shaft.spec.half[0], shaft.spec.half[1]);  // to a rim of an end cap
  walls.push_back(shaft);
  return walls;
}

WallInput rotating_grid_wall(const geometry::SdfGrid& g, const char* name, int material, bool containment) {
  WallInput w;
  w.name = name;
  w.spec.kind = WallKind::grid;
  w.spec.material = material;
  w.spec.rotating = true;
  w.spec.containment = containment;
  w.spec.grid = g.shape;
  w.phi = g.phi;
  w.grad = g.grad;
  return w;
}

}  // namespace tumble::app

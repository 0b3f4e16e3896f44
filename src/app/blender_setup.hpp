// app/blender_setup: turns a blender case into a Model and back into
// results, on the host: the vessel and baffle grids (geometry/), the filling
// lattice, the loading profiles, the body-frame view of the particles for
// the mixing analysis (analysis/) and the snapshot frames (io/). No Kokkos.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "analysis/mixing_indices.hpp"
#include "config/case_file.hpp"
#include "model/model.hpp"
#include "geometry/sdf_grid.hpp"
#include "geometry/tote_blender.hpp"
#include "io/snapshots.hpp"

namespace tumble::app {

// How the mixing analysis sees a blender case: the axis, its centre, the
// cell size and the origin of the 3-D cell grid (fixed in the body frame, so
// cells do not move from sample to sample).
struct AnalysisFrame {
  Vec3 axis{1, 0, 0}, centre{0, 0, 0};
  double cell_size = 0;
  int min_particles = 1;
  std::array<double, 3> origin{0, 0, 0};
};
struct BlenderWorld {
  Model model;                 // walls, materials, particles (uncoloured), rotation (disabled until settled)
  double free_volume = 0;      // m3, from the vessel grid
  double closed_form_volume = 0;
  double grid_spacing = 0;
  std::size_t grid_bytes = 0;
  double revolution_time = 0;  // s per revolution
  AnalysisFrame analysis;      // the rotation axis and centre are model.rotation's
};

// Builds the walls and the filling. `log` receives one line per stage.
BlenderWorld make_blender_world(const config::CaseConfig& c, std::vector<std::string>& log);

// A grid wall that turns with the blender body, from a voxelised grid.
WallInput rotating_grid_wall(const geometry::SdfGrid& g, const char* name, int material, bool containment);
// A plane wall that turns with the body: one face of the vessel cavity
// (body frame), containing (behind it is outside the vessel).
WallInput rotating_plane_wall(const geometry::FacePlane& f, const std::string& name, int material);
// The baffle as exact solids turning with the body (`[baffle] walls =
// "solids"`): one box wall per blade and a cylinder wall for the shaft,
// so that a particle in a blade/shaft junction feels both surfaces.
std::vector<WallInput> baffle_solid_walls(const geometry::BaffleParams& b, int material);

// Only the geometry (for `tumble geometry` and for tests).
struct VesselGrids {
  geometry::SdfGrid vessel, baffle;
  bool has_baffle = false;
  std::vector<geometry::SdfGrid> bodies;  // one per [[body]], in the case's order (c.blender->bodies)
  double closed_form_volume = 0;           // the vessel's less the baffle's and each body mesh's
  // Where each grid came from: read from or built into the cache (its path
  // and size), and why a cache file present was not used.
  std::vector<std::string> cache_notes;
};
// Builds the grids; throws InputError for a [[body]] the vessel's walls
// would pass through as it turns (a fixed body less than the largest bead
// radius from them at any angle) or one with no part in the free volume.
VesselGrids make_vessel_grids(const config::CaseConfig& c);

// The part of the vessel grid's free volume that the baffle and the bodies
// take: their union, each overlap and any part in the walls counted once
// (geometry::volume_taken on the vessel's nodes); without [[body]]s the
// baffle's own grid volume, as before bodies existed. The free volume a run
// reports is the vessel grid's less this.
double material_volume(const VesselGrids& g);

// Species of every particle (indexed by global id) for a loading profile,
// from positions in the body frame (indexed by id). Equal counts: the split
// plane has the orientation SPEC.md gives and sits at the median.
std::vector<int> loading_species(const std::string& profile, const std::vector<std::array<double, 3>>& body_positions,
                                 Vec3 axis, Vec3 centre, unsigned seed);

// Lab -> body frame: p_b = R^T (x - c) + c, for n particles (x is n*3).
std::vector<std::array<double, 3>> to_body_frame(const std::vector<double>& x, const Mat3& rotation, Vec3 centre);

AnalysisFrame analysis_frame(const config::CaseConfig& c);

analysis::MixingSample mixing_sample(const std::vector<std::array<double, 3>>& body, const std::vector<int>& species,
                                     const AnalysisFrame& frame, double revolutions, double time);

}  // namespace tumble::app

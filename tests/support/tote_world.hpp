// tests/support/tote_world: a small blender Model built from the geometry
// library directly (no case file; only app's rotating_grid_wall): the default 14-L tote of
// SPEC.md section 2 voxelised into a rotating grid wall, optionally the
// default five-bladed baffle as a second one, and beads on a jittered lattice
// from the outlet up. Also the exact distances of the same solids, for
// checks that must not trust the grid. Plain header (no Eigen, no Kokkos):
// the implementation, tote_world.cpp, is host-only.
#pragma once
#include <vector>

#include "core/vec3.hpp"
#include "model/model.hpp"

namespace tumble::test {

struct ToteWorld {
  Model model;             // walls[0] the vessel, walls[1] the baffle (if any); rotation set, not enabled
  double revolution_time;  // s
};

// count beads of the given diameter (soft glass, SPEC.md section 3, e = 0.9,
// mu_s 0.3, mu_r 0.01), the axis offset 30 degrees about z through the bin
// centre at mid-height (SPEC.md section 2), turning at rpm after a 0.2 s
// ramp. Grids of the given spacing, cached in the process.
ToteWorld tote_world(int count, double diameter, bool baffle, double rpm, double spacing);

// Exact signed distance (geometry/solid.hpp, host) of body-frame points to
// the tote's walls and to the default baffle: positive in the free volume.
struct Clearance {
  double vessel;
  double baffle;  // 1e3 m when there is no baffle
};
std::vector<Clearance> exact_clearance(const std::vector<Vec3>& body_points, bool baffle);

}  // namespace tumble::test

namespace tumble::test {

// The default tote's 10 cavity faces (lid, outlet, four bin walls, four
// hopper walls) as rotating plane walls, as `vessel_walls = "planes"` builds
// them (app's rotating_plane_wall), material 0.
std::vector<WallInput> tote_plane_walls();

// The default baffle (in the default tote) with the given number of blades
// as `[baffle] walls = "solids"` builds it (app's baffle_solid_walls): a box
// wall per blade, then the shaft's cylinder, material 0.
std::vector<WallInput> baffle_solid_walls(int blades = 5);
// The exact distance from x (body frame) to each part of the default
// baffle and the part's outward unit normal there, from the host geometry
// (geometry::make_plate / make_cylinder, as make_baffle builds them, and a
// central difference of their distances): blades first, then the shaft.
struct PartDistance {
  double distance;
  Vec3 normal;
};
std::vector<PartDistance> baffle_part_distances(Vec3 x, int blades = 5);

// The default tote's half width, bin height and hopper height (m).
struct ToteSize {
  double half_width, bin_height, hopper_height, outlet_half_width;
};
ToteSize tote_size();

}  // namespace tumble::test

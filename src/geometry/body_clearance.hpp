// geometry/body_clearance: whether a body inside a turning vessel keeps
// clear of the vessel's walls. A body fixed in the lab frame sees the walls
// turn round it: in the vessel frame each of its points runs round a circle
// about the rotation axis, and the vessel's signed distance must stay
// positive (free volume) along every circle. Checked on points sampled over
// the body's surface (the material is bounded by it, and the walls enter the
// material through the surface first) at angles over a full turn. Host only
// (Eigen, OpenMP); the vessel is read through its grid (grid_sampling.hpp).
#pragma once
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "geometry/sdf_grid.hpp"
#include "geometry/triangle_mesh.hpp"

namespace tumble::geometry {

// Points on the mesh's surface no farther than `spacing` from the nearest
// of them along a triangle: every vertex, and on each triangle a lattice
// a + (i (b - a) + j (c - a)) / n (i + j <= n, n = ceil(longest edge /
// spacing)) with its centroid; at n = 1 the centroid only (and the
// vertices). Edge points are shared by neighbouring triangles and appear
// twice. Degenerate triangles add their vertices only.
std::vector<Eigen::Vector3d> surface_samples(const TriangleMesh& mesh, double spacing);

// One sample of the vessel's distance at a body point.
struct ClearanceSample {
  double phi = 0;               // the vessel's signed distance there, m (> 0 in the free volume)
  double angle = 0;             // rad the vessel has turned (right-handed about the axis) when it is reached
  Eigen::Vector3d point{0, 0, 0};      // the body's point, in the frame it was placed in (lab = vessel at angle 0)
  Eigen::Vector3d in_vessel{0, 0, 0};  // where that point is in the vessel frame then
  bool in_grid = true;          // false: beyond the vessel grid's node box (outside the vessel)
};

struct Clearance {
  ClearanceSample least;     // the sample nearest the walls (or deepest in them)
  ClearanceSample greatest;  // the sample deepest in the free volume
  std::size_t samples = 0;   // distances evaluated
};

// The vessel's signed distance (its grid, phi > 0 free) at `points` turned
// about the axis through `centre` along `axis` (unit) by the vessel's angle:
// a point p fixed in the lab is at R(angle)^T (p - c) + c in the vessel frame.
// `full_turn` false: the angle 0 only (a body turning with the vessel).
// `full_turn` true: angles over a whole turn, each point at its own step, so
// that it moves at most `step` (m) along its circle between samples; with
// the surface sampled at `step` too, and phi 1-Lipschitz, the true least
// distance is within about `step` of the sampled one. `step` > 0; an empty
// `points` gives samples = 0 and default samples.
Clearance vessel_clearance(const SdfGrid& vessel, const std::vector<Eigen::Vector3d>& points,
                           const Eigen::Vector3d& axis, const Eigen::Vector3d& centre, double step, bool full_turn);

}  // namespace tumble::geometry

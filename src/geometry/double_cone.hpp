// geometry/double_cone: a double-cone blender, two truncated cones base to
// base about the body z axis with an optional cylindrical band between them,
// closed flat at both ends. Origin at the centre of the band; the rotation
// axis is horizontal through the band (the body x axis by default).
// Body frame, metres.
#pragma once
#include "geometry/bounding_box.hpp"
#include "geometry/solid.hpp"
#include "geometry/surface_export.hpp"

namespace tumble::geometry {

// Defaults are assumed (a small laboratory blender).
struct DoubleConeParams {
  double radius = 0.120;       // of the band and the cones' common base
  double band_height = 0.050;  // cylindrical band, 0 for none
  double cone_height = 0.100;  // each cone, from the band to its flat end
  double end_radius = 0.030;   // of each cone's flat end; 0 for a pointed tip
};

// Throws InputError("geometry: double_cone.<param> ...").
void validate(const DoubleConeParams& p);

// The profile in (rho, z): the axis, the two ends, the cones and the band.
std::vector<Eigen::Vector2d> double_cone_profile(const DoubleConeParams& p);

// The complement of the revolved profile: a convex solid of revolution,
// exact everywhere (make_revolved_polygon).
SolidPtr make_double_cone_walls(const DoubleConeParams& p);

// pi R^2 h_band + 2 pi h_cone / 3 (R^2 + R r + r^2).
double double_cone_volume_closed_form(const DoubleConeParams& p);

BoundingBox double_cone_bounds(const DoubleConeParams& p);

// 96 segments about the axis, vertices on the surface; normals inwards.
SurfaceMesh double_cone_surface(const DoubleConeParams& p);

}  // namespace tumble::geometry

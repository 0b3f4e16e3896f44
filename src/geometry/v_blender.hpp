// geometry/v_blender: a V-blender (twin shell), two closed cylinders of equal
// radius joined in a V by a mitre: each arm is its cylinder cut by the plane
// that bisects the two axes (x = 0), so the arms meet in one plane ellipse
// and do not overlap. Body frame: the V in the x-z plane, arms up, the
// axes meeting at the origin at angle_deg, arm +x along
// (sin a, 0, cos a) with a = angle_deg / 2. The rotation axis is horizontal
// in the V's plane, through both arms: the x axis at axis_height. Metres.
#pragma once
#include "geometry/bounding_box.hpp"
#include "geometry/solid.hpp"
#include "geometry/surface_export.hpp"

namespace tumble::geometry {

// Defaults are assumed (a small laboratory V-blender).
struct VBlenderParams {
  double arm_radius = 0.060;
  double arm_length = 0.200;  // along an arm's axis from the origin (where the axes meet) to its flat end
  double angle_deg = 75.0;    // between the two arms' axes
};

// Throws InputError("geometry: v_blender.<param> ..."); the arm must be
// long enough that its end cap clears the mitre plane, L > R cot(a).
void validate(const VBlenderParams& p);

// The walls, exact everywhere: the distance to the cavity's boundary is the
// least over its patches (each arm's wall on its side of the mitre, its
// end cap), each the nearest point's foot if it lies on the patch, else
// the nearest point of the patch's edges (the mitre ellipse, the cap's rim):
// distance to a cylinder from a point has no other minimum (solid.hpp).
SolidPtr make_v_blender_walls(const VBlenderParams& p);

// 2 pi R^2 L: the mitre plane passes through each arm's axis at the
// origin, so each arm holds pi R^2 times its length on the axis.
double v_blender_volume_closed_form(const VBlenderParams& p);

BoundingBox v_blender_bounds(const VBlenderParams& p);

// The default axis height: the middle of the arms' axes, (L/2) cos a.
double v_blender_axis_height(const VBlenderParams& p);

// Each arm as 96 strips from the mitre ellipse to the cap, and the cap;
// vertices on the surface, normals inwards.
SurfaceMesh v_blender_surface(const VBlenderParams& p);

// Distance from (u, v) to the ellipse u^2/a^2 + v^2/b^2 = 1 (a >= b > 0),
// by Eberly's bisection ("Distance from a point to an ellipse, an
// ellipsoid, or a hyperellipsoid", Geometric Tools, 2013); exposed for tests.
double distance_to_ellipse(double u, double v, double a, double b);

}  // namespace tumble::geometry

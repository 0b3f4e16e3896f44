// geometry/solid: solids described by signed distance functions (SDFs) in the
// body frame, negative inside the material, positive outside. Host only: the
// device never evaluates a Solid, it samples the grid made from one
// (geometry/sdf_grid.hpp).
//
// Exactness. A primitive's distance() is the exact Euclidean signed distance.
// Compositions are exact only in part of space (Quilez, "Interior SDFs";
// Hart 1996, "Sphere tracing", sec. 3):
//   union        min(a, b)    exact outside the union (distance to A u B is
//                             the smaller distance), only an upper bound of
//                             the depth inside it;
//   intersection max(a, b)    exact inside the intersection, a lower bound of
//                             the distance outside it;
//   difference   max(a, -b)   = intersection with the complement: exact
//                             inside, a lower bound outside;
//   complement   -a           exact everywhere;
//   rigid motion              exact everywhere.
// Where a composition is only a bound, its zero set is still exact, so
// voxelised volumes are right, but a contact there would see a wrong depth.
// The tote cavity is therefore one convex polyhedron (exact on both sides),
// not a union of a box and a frustum: the union's inside would show a false
// wall at the bin/hopper junction.
//
// distance() must be thread-safe (voxelise() calls it from OpenMP threads):
// solids are immutable after construction.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products and rotations, used with every solid
#include <memory>
#include <vector>

namespace tumble::geometry {

class Solid {
 public:
  virtual ~Solid() = default;
  // Signed distance from p to the solid's surface: < 0 inside the material.
  virtual double distance(const Eigen::Vector3d& p) const = 0;
};

using SolidPtr = std::shared_ptr<const Solid>;

// Central-difference gradient of s.distance() with the given step (m); the
// reference the grid's gradients are tested against.
Eigen::Vector3d numerical_gradient(const Solid& s, const Eigen::Vector3d& p, double step);

// --- primitives (exact) -----------------------------------------------------

// Material on the side opposite to `outward_normal` (need not be unit length,
// must be non-zero): distance = (p - point) . n / |n|.
SolidPtr make_half_space(const Eigen::Vector3d& point, const Eigen::Vector3d& outward_normal);

// Box with the given centre and half extents along its own axes; the columns
// of `rotation` are those axes in the body frame (orthonormal, checked).
// Exact SDF: |max(q, 0)| + min(max_i q_i, 0) with q = |R^T (p - c)| - h
// (Quilez, "Distance functions": box).
SolidPtr make_box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half_extents,
                  const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity());

// Thin oriented box: extends +-half_u along u, +-half_v along normal x u and
// +-thickness/2 along normal. u is made orthogonal to normal (must not be
// parallel to it).
SolidPtr make_plate(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal,
                    const Eigen::Vector3d& u, double half_u, double half_v, double thickness);

// Finite solid cylinder: axis through `centre` along `axis` (non-zero, any
// length), radius and total length. Exact SDF with d = (rho - r, |h| - L/2):
// min(max(d), 0) + |max(d, 0)|.
SolidPtr make_cylinder(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                       double radius, double length);

// Convex polyhedron from vertices and faces (vertex indices in order around
// each face, either orientation: faces are oriented outward here). Checked:
// faces planar, solid convex, no repeated vertices in a face. Exact SDF:
// inside, -min over faces of the distance to the face plane (exact for a
// convex solid); outside, the distance to the nearest face polygon among the
// faces whose plane the point lies outside of (the nearest boundary point is
// on such a face).
SolidPtr make_convex_polyhedron(const std::vector<Eigen::Vector3d>& vertices,
                                const std::vector<std::vector<int>>& faces);

// Square frustum about the z axis: square of half width half_low at z_low,
// half_high at z_high (z_low < z_high, both half widths > 0). A convex
// polyhedron, so exact.
SolidPtr make_square_frustum(double z_low, double half_low, double z_high, double half_high);

// Solid of revolution about the axis through `centre` along `axis` (non-zero)
// of a simple polygon `profile` in the meridian half-plane: each vertex is
// (rho, h), rho >= 0 the distance from the axis, h the position along it.
// Edges lying on the axis (rho = 0 at both ends) are not surfaces: they
// close the profile through the solid's inside. Exact SDF: a point's nearest
// surface point lies in its own meridian half-plane, so the distance is the
// 2-D distance from (rho, h) to the profile's edges off the axis, signed by
// the crossing test (negative inside). Convex or not: a cone, a frustum, a
// double cone, or the region outside a hopper (geometry/bohle_tote).
SolidPtr make_revolved_polygon(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                               const std::vector<Eigen::Vector2d>& profile);

// --- compositions (see the exactness table above) ---------------------------

SolidPtr make_union(std::vector<SolidPtr> parts);
SolidPtr make_union(SolidPtr a, SolidPtr b);
SolidPtr make_intersection(std::vector<SolidPtr> parts);
SolidPtr make_intersection(SolidPtr a, SolidPtr b);
SolidPtr make_difference(SolidPtr a, SolidPtr b);  // a without b
SolidPtr make_complement(SolidPtr a);
// p -> s(R^T (p - t)): the solid rotated by R (orthonormal) then moved by t.
SolidPtr make_transformed(SolidPtr s, const Eigen::Matrix3d& rotation,
                          const Eigen::Vector3d& translation);

}  // namespace tumble::geometry

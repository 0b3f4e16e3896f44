// geometry/exact_surfaces: the vessel and baffle as small exact triangle
// meshes (from their parameters, not from a grid), for showing them turning
// with the particles in ParaView (the snapshot series' vessel.xdmf and
// baffle.xdmf). Every triangle has a non-zero area: the tote is its 10
// faces (20 triangles), the baffle a polygonal shaft with caps and one box
// per blade. Body frame, metres.
#pragma once
#include "geometry/baffle.hpp"
#include "geometry/surface_export.hpp"
#include "geometry/tote_blender.hpp"

namespace tumble::geometry {

// Appends a convex planar polygon (vertices in order) as a triangle fan,
// turned so that its normal points along `outward`.
void add_polygon(SurfaceMesh& m, const std::vector<Eigen::Vector3d>& poly, const Eigen::Vector3d& outward);
// A closed box from its centre, three orthogonal unit axes and half sizes,
// counter-clockwise seen from outside.
void add_box(SurfaceMesh& m, const Eigen::Vector3d& centre, const Eigen::Vector3d axes[3], const double half[3]);

// The surface of revolution of `profile` ((rho, h) vertices, as for
// make_revolved_polygon) about the axis through `centre`, each edge off the
// axis a ring of `segments` quads (triangles where a vertex is on it), the
// vertices on the true surface; normals point into the profile's inside.
void add_revolved_surface(SurfaceMesh& m, const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                          const std::vector<Eigen::Vector2d>& profile, int segments);

// The cavity's boundary, each triangle counter-clockwise seen from inside.
SurfaceMesh tote_surface(const ToteParams& p);

// The shaft as a prism of `segments` sides (its vertices on the cylinder)
// with both end caps, and each blade as its box from the shaft axis out to
// blade_width (the part inside the shaft is hidden by it). Closed pieces,
// each counter-clockwise seen from outside; they overlap where a blade
// enters the shaft (a picture, not a solid).
SurfaceMesh baffle_surface(const BaffleParams& p, int segments = 48);

// Volume enclosed by closed, consistently oriented pieces (divergence
// theorem; positive when counter-clockwise seen from outside).
double enclosed_volume(const SurfaceMesh& m);

}  // namespace tumble::geometry

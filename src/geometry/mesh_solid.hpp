// geometry/mesh_solid: the volume a triangle surface encloses as a Solid
// (negative inside, solid.hpp), robust to what real CAD exports contain.
// The sign is the generalised winding number (Jacobson, Kavan and
// Sorkine-Hornung 2013, "Robust inside-outside segmentation using
// generalized winding numbers"): inside where it exceeds 1/2, so small
// holes, duplicate vertices and flipped triangles do not flip it; evaluated
// hierarchically over a bounding-volume tree with far clusters taken as
// dipoles (Barill et al. 2018, "Fast winding numbers for soups and
// clouds"). Before that, a triangle facing against most of its connected
// patch is turned round (else points within about its size inside it would
// read as outside), and a mesh of negative signed volume is turned inside
// out; patches are not re-oriented against each other, so the inner shell of
// a hollow body keeps facing its cavity. The magnitude is the exact distance
// to the nearest triangle (closest point on a triangle, Ericson 2005, sec.
// 5.1.5), found through the same tree (geometry/mesh_tree.hpp). Host only;
// thread-safe after construction. Cost: a few microseconds a query for a few
// thousand triangles, about 10 s for a 3.4 M-node grid on 2 threads.
#pragma once
#include "geometry/solid.hpp"
#include "geometry/triangle_mesh.hpp"

namespace tumble::geometry {

// Negative inside the surface, whichever way its triangles face.
// Degenerate triangles (detail::is_degenerate) are dropped. Throws
// InputError for a mesh without triangles of non-zero area or with a
// non-finite vertex.
SolidPtr make_mesh_solid(const TriangleMesh& mesh);

// The winding number at p (1 inside a closed surface, 0 outside, either
// orientation counted as positive; within 1e-2 of the exact sum), exposed
// for tests and diagnostics. Throws std::invalid_argument unless mesh_solid
// came from make_mesh_solid itself (not a composition of it).
double winding_number(const Solid& mesh_solid, const Eigen::Vector3d& p);

}  // namespace tumble::geometry

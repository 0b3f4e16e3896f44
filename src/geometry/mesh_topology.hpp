// geometry/mesh_topology: how the triangles of a TriangleMesh meet, shared by
// the checks (check_mesh) and the solid (make_mesh_solid): vertices that sit
// at the same position, edges and how many triangles use them, and the two
// orientation classes of each connected patch. Host only; internal to the
// mesh module (namespace detail).
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "geometry/triangle_mesh.hpp"

namespace tumble::geometry::detail {

// For every vertex, the smallest index of a vertex at exactly the same
// position. Topology is built on these ids, so duplicated vertices (a soup,
// or a CAD export that splits the surface at feature lines) leave no crack.
// Coordinates must be finite.
std::vector<int> position_ids(const std::vector<Eigen::Vector3d>& vertices);

// A zero-area triangle: a repeated corner, or |(b - a) x (c - a)| at or below
// 1e-12 of the square of its longest edge (collinear corners up to rounding),
// for which the closest-point and solid-angle formulas lose their meaning.
bool is_degenerate(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

struct MeshTopology {
  // Triangles in position ids; `linked` is false where two corners share a
  // position (such a triangle has no edges).
  std::vector<std::array<int, 3>> triangles;
  std::vector<char> linked;
  std::size_t boundary_edges = 0;      // used by one triangle
  std::size_t non_manifold_edges = 0;  // used by three or more
  // Loops of boundary edges: connected sets of boundary edges, each as its
  // position ids.
  std::vector<std::vector<int>> boundary_loops;
  // Orientation classes. Two triangles sharing an edge used by exactly those
  // two are consistent when they run the edge in opposite directions. A
  // breadth-first walk over such edges gives every triangle a patch
  // (connected component) and a class 0/1 relative to the patch's first
  // triangle; `minority[t]` is true when t's class is the smaller one of its
  // patch (ties: class 1), i.e. t faces against most of its neighbours.
  std::vector<int> patch;
  std::vector<char> minority;
  std::size_t minority_count = 0;
};

// Throws InputError for a non-finite vertex, std::invalid_argument for a
// corner index out of range (a mesh not made by read_mesh_file or placed).
MeshTopology mesh_topology(const TriangleMesh& mesh);

}  // namespace tumble::geometry::detail

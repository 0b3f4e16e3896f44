// geometry/triangle_mesh: a user's CAD surface (STL, ASCII or binary, or
// OBJ) read through assimp, placed into the body frame, and checked before
// it becomes a solid (mesh_solid.hpp): holes, zero or inverted volume, and
// triangles too coarse or too fine for the grid that will sample it.
// Host only (Eigen; never Kokkos).
#pragma once
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/bounding_box.hpp"

namespace tumble::geometry {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // vertex indices
};

// How a file's coordinates become body-frame metres:
// p_body = R (scale * p_file) + translation, R = Rz(rz) Ry(ry) Rx(rx) with
// rotation_deg = (rx, ry, rz) in degrees about the body axes (x turned first).
struct MeshPlacement {
  double scale = 1.0;  // file unit in metres (0.001 for a file in mm)
  Eigen::Vector3d rotation_deg{0.0, 0.0, 0.0};
  Eigen::Vector3d translation{0.0, 0.0, 0.0};
};

// Reads an STL (ASCII or binary) or OBJ file (by extension, any case);
// vertices at exactly the same position are merged, so that a triangle soup
// (every STL) becomes a connected surface; vertices are numbered in order of
// first use. Throws InputError naming the file for a missing or unreadable
// file, an empty or damaged one, an unknown format or a file without
// triangles. Coordinates are the file's (binary STL: float32).
TriangleMesh read_mesh_file(const std::string& path);

// The mesh with every vertex moved by the placement.
TriangleMesh placed(const TriangleMesh& mesh, const MeshPlacement& placement);

// What check_mesh found. The edges are those between vertex positions, so
// duplicated vertices leave no crack; a triangle with two corners at one
// position has no edges.
struct MeshReport {
  std::size_t triangles = 0;
  std::size_t degenerate_triangles = 0;  // zero area (dropped by make_mesh_solid)
  std::size_t boundary_edges = 0;        // edges used by one triangle only
  std::size_t holes = 0;                 // closed loops of boundary edges
  double largest_hole = 0;               // m: the largest loop's greatest vertex-to-vertex span
  std::size_t non_manifold_edges = 0;    // edges used by more than two triangles
  std::size_t flipped_triangles = 0;     // orientation against their neighbours': per connected
                                         // patch, the smaller of its two orientation classes
  double signed_volume = 0;              // m^3, divergence theorem; > 0 for outward normals
  double area = 0;                       // m^2
  double shortest_edge = 0, longest_edge = 0;  // m
  BoundingBox bounds{};
};
MeshReport check_mesh(const TriangleMesh& mesh);

// Refuses a mesh that cannot make a trustworthy grid of spacing h, with a
// message that starts with `where` (file:line: [section] key): no
// triangles; a hole wider than h (with its size and the count of holes);
// zero volume (|signed volume| below h^3); a box thinner than 4 h along
// some axis (too coarse a grid: the grid would not resolve it). Inverted
// meshes (negative signed volume) and flipped triangles are accepted,
// because the winding-number sign does not depend on orientation; they are
// reported through `warnings`, as are holes narrower than h and triangles
// much finer than h (shortest edge below h / 100: harmless, but slow).
void require_usable(const MeshReport& report, double h, const std::string& where,
                    std::vector<std::string>& warnings);

}  // namespace tumble::geometry

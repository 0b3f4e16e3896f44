// geometry/mesh_check: check_mesh and require_usable (triangle_mesh.hpp):
// what a user's mesh contains, and whether a grid can trust it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <Eigen/Geometry>

#include "core/error.hpp"
#include "geometry/mesh_topology.hpp"
#include "geometry/triangle_mesh.hpp"

namespace tumble::geometry {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// Greatest distance between two vertices of a loop. Quadratic in the loop's
// length; a hole a user must close has few vertices, and an open rim of a
// few thousand costs milliseconds.
double span(const std::vector<Eigen::Vector3d>& vertices, const std::vector<int>& loop) {
  double d2 = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i)
    for (std::size_t j = i + 1; j < loop.size(); ++j)
      d2 = std::max(d2, (vertices[loop[i]] - vertices[loop[j]]).squaredNorm());
  return std::sqrt(d2);
}

}  // namespace

MeshReport check_mesh(const TriangleMesh& mesh) {
  MeshReport r;
  r.triangles = mesh.triangles.size();
  const detail::MeshTopology top = detail::mesh_topology(mesh);
  if (mesh.triangles.empty()) return r;
  r.boundary_edges = top.boundary_edges;
  r.non_manifold_edges = top.non_manifold_edges;
  r.holes = top.boundary_loops.size();
  for (const auto& loop : top.boundary_loops) r.largest_hole = std::max(r.largest_hole, span(mesh.vertices, loop));
  r.flipped_triangles = top.minority_count;

  r.bounds = {mesh.vertices[mesh.triangles[0][0]], mesh.vertices[mesh.triangles[0][0]]};
  for (const auto& t : mesh.triangles)
    for (int c : t) r.bounds = {r.bounds.lo.cwiseMin(mesh.vertices[c]), r.bounds.hi.cwiseMax(mesh.vertices[c])};
  // Volume about the box centre: the terms then stay of the mesh's size
  // however far the file's origin is.
  const Eigen::Vector3d o = 0.5 * (r.bounds.lo + r.bounds.hi);
  double six_v = 0.0, two_a = 0.0;
  r.shortest_edge = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3d a = mesh.vertices[mesh.triangles[t][0]] - o, b = mesh.vertices[mesh.triangles[t][1]] - o,
                          c = mesh.vertices[mesh.triangles[t][2]] - o;
    six_v += a.dot(b.cross(c));
    two_a += (b - a).cross(c - a).norm();
    if (detail::is_degenerate(a, b, c)) ++r.degenerate_triangles;
    // Edges between distinct positions only: a repeated corner is already
    // counted as a degenerate triangle.
    if (!top.linked[t]) continue;
    for (const double e : {(b - a).norm(), (c - b).norm(), (a - c).norm()}) {
      r.shortest_edge = std::min(r.shortest_edge, e);
      r.longest_edge = std::max(r.longest_edge, e);
    }
  }
  if (!std::isfinite(r.shortest_edge)) r.shortest_edge = 0.0;
  r.signed_volume = six_v / 6.0;
  r.area = 0.5 * two_a;
  return r;
}

void require_usable(const MeshReport& report, double h, const std::string& where,
                    std::vector<std::string>& warnings) {
  const auto refuse = [&](const std::string& what) { throw InputError(where + ": " + what); };
  if (report.triangles == report.degenerate_triangles)
    refuse(report.triangles == 0 ? "the mesh has no triangles"
                                 : "every one of the mesh's " + std::to_string(report.triangles) +
                                       " triangles has zero area");
  const double volume = std::abs(report.signed_volume);
  // Checked before the holes: a flat or open sheet has one hole as large as
  // itself, and "encloses no volume" is the truer complaint.
  if (volume < h * h * h)
    refuse("the mesh encloses no volume (" + num(report.signed_volume) + " m^3, below h^3 = " + num(h * h * h) +
           " m^3 for the grid spacing h = " + num(h) + " m): a flat or open surface is not a solid");
  if (report.holes > 0 && report.largest_hole > h)
    refuse("the mesh has " + std::to_string(report.holes) + (report.holes == 1 ? " hole" : " holes") +
           " (loops of edges used by one triangle only), the largest " + num(report.largest_hole) +
           " m across, wider than the grid spacing h = " + num(h) +
           " m; the inside would leak through it: close the surface in CAD");
  const Eigen::Vector3d size = report.bounds.hi - report.bounds.lo;
  const int thin_axis = static_cast<int>(std::min_element(size.data(), size.data() + 3) - size.data());
  if (size[thin_axis] < 4.0 * h)
    refuse(std::string("the mesh is only ") + num(size[thin_axis]) + " m thick along " + "xyz"[thin_axis] +
           ", less than 4 grid spacings (h = " + num(h) + " m): the grid is too coarse to resolve it");

  if (report.signed_volume < 0)
    warnings.push_back(where + ": the mesh's triangles face inwards (signed volume " + num(report.signed_volume) +
                       " m^3); accepted, the inside is found whichever way they face");
  if (report.flipped_triangles > 0)
    warnings.push_back(where + ": " + std::to_string(report.flipped_triangles) +
                       " triangles face against their neighbours; accepted");
  if (report.holes > 0)
    warnings.push_back(where + ": the mesh has " + std::to_string(report.holes) + " small holes (largest " +
                       num(report.largest_hole) + " m, below the grid spacing); accepted");
  if (report.non_manifold_edges > 0)
    warnings.push_back(where + ": " + std::to_string(report.non_manifold_edges) +
                       " edges are shared by more than two triangles");
  if (report.degenerate_triangles > 0)
    warnings.push_back(where + ": " + std::to_string(report.degenerate_triangles) +
                       " zero-area triangles are ignored");
  if (report.shortest_edge > 0 && report.shortest_edge < h / 100)
    warnings.push_back(where + ": the shortest edge is " + num(report.shortest_edge) +
                       " m, far below the grid spacing " + num(h) +
                       " m: harmless, but a coarser export would voxelise faster");
}

}  // namespace tumble::geometry

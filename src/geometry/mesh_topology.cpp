// geometry/mesh_topology: edges, boundary loops and orientation classes of a
// triangle mesh (see the header).
#include "geometry/mesh_topology.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>
#include <Eigen/Geometry>

#include "core/error.hpp"

namespace tumble::geometry::detail {
namespace {

struct EdgeUse {
  int lo, hi;    // position ids, lo < hi
  int triangle;
  bool forward;  // the triangle runs the edge from lo to hi
};

// Union-find over position ids, for the boundary loops.
struct Components {
  std::vector<int> parent;
  explicit Components(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

}  // namespace

std::vector<int> position_ids(const std::vector<Eigen::Vector3d>& vertices) {
  std::vector<int> order(vertices.size());
  std::iota(order.begin(), order.end(), 0);
  const auto key = [&](int i) { return std::make_tuple(vertices[i].x(), vertices[i].y(), vertices[i].z(), i); };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  std::vector<int> id(vertices.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const bool same = k > 0 && vertices[order[k]] == vertices[order[k - 1]];
    // Within a run of equal positions the indices ascend, so the first is the smallest.
    id[order[k]] = same ? id[order[k - 1]] : order[k];
  }
  return id;
}

bool is_degenerate(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return !((b - a).cross(c - a).norm() > 1e-12 * longest2);
}

MeshTopology mesh_topology(const TriangleMesh& mesh) {
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (!mesh.vertices[v].allFinite())
      throw InputError("geometry: mesh vertex " + std::to_string(v) + " has a non-finite coordinate");
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c : mesh.triangles[t])
      if (c < 0 || static_cast<std::size_t>(c) >= mesh.vertices.size())
        throw std::invalid_argument("geometry: mesh triangle " + std::to_string(t) + " has corner " +
                                    std::to_string(c) + " of " + std::to_string(mesh.vertices.size()) + " vertices");
  MeshTopology top;
  const std::size_t n_tri = mesh.triangles.size();
  const std::vector<int> id = position_ids(mesh.vertices);
  top.triangles.resize(n_tri);
  top.linked.assign(n_tri, 0);
  std::vector<EdgeUse> edges;
  edges.reserve(3 * n_tri);
  for (std::size_t t = 0; t < n_tri; ++t) {
    auto& tri = top.triangles[t];
    for (int k = 0; k < 3; ++k) tri[k] = id[mesh.triangles[t][k]];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) continue;
    top.linked[t] = 1;
    for (int k = 0; k < 3; ++k) {
      const int u = tri[k], v = tri[(k + 1) % 3];
      edges.push_back({std::min(u, v), std::max(u, v), static_cast<int>(t), u < v});
    }
  }
  std::sort(edges.begin(), edges.end(),
            [](const EdgeUse& a, const EdgeUse& b) { return std::tie(a.lo, a.hi, a.triangle) < std::tie(b.lo, b.hi, b.triangle); });

  // Neighbours across manifold edges (compressed rows), with whether the two
  // run the shared edge the same way (inconsistent orientation).
  std::vector<std::array<int, 2>> links;  // (neighbour, same direction)
  std::vector<int> link_from;
  Components loops(mesh.vertices.size());
  std::vector<int> boundary_vertices;
  for (std::size_t b = 0; b < edges.size();) {
    std::size_t e = b + 1;
    while (e < edges.size() && edges[e].lo == edges[b].lo && edges[e].hi == edges[b].hi) ++e;
    const std::size_t uses = e - b;
    if (uses == 1) {
      ++top.boundary_edges;
      loops.join(edges[b].lo, edges[b].hi);
      boundary_vertices.push_back(edges[b].lo);
      boundary_vertices.push_back(edges[b].hi);
    } else if (uses == 2) {
      const int same = edges[b].forward == edges[b + 1].forward ? 1 : 0;
      link_from.push_back(edges[b].triangle);
      links.push_back({edges[b + 1].triangle, same});
      link_from.push_back(edges[b + 1].triangle);
      links.push_back({edges[b].triangle, same});
    } else {
      ++top.non_manifold_edges;
    }
    b = e;
  }

  std::sort(boundary_vertices.begin(), boundary_vertices.end());
  boundary_vertices.erase(std::unique(boundary_vertices.begin(), boundary_vertices.end()), boundary_vertices.end());
  std::vector<int> loop_of(mesh.vertices.size(), -1);
  for (int v : boundary_vertices) {
    const int root = loops.find(v);
    if (loop_of[root] < 0) {
      loop_of[root] = static_cast<int>(top.boundary_loops.size());
      top.boundary_loops.emplace_back();
    }
    top.boundary_loops[loop_of[root]].push_back(v);
  }

  std::vector<int> row(n_tri + 1, 0);
  for (int t : link_from) ++row[t + 1];
  std::partial_sum(row.begin(), row.end(), row.begin());
  std::vector<std::array<int, 2>> adjacent(links.size());
  {
    std::vector<int> fill(row.begin(), row.end() - 1);
    for (std::size_t k = 0; k < links.size(); ++k) adjacent[fill[link_from[k]]++] = links[k];
  }

  top.patch.assign(n_tri, -1);
  top.minority.assign(n_tri, 0);
  std::vector<char> cls(n_tri, 0);
  std::vector<int> queue;
  for (std::size_t start = 0; start < n_tri; ++start) {
    if (!top.linked[start] || top.patch[start] >= 0) continue;
    const int p = static_cast<int>(start);  // a patch is named by its first triangle
    queue.assign(1, p);
    top.patch[p] = p;
    std::size_t class1 = 0;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int t = queue[q];
      class1 += cls[t];
      for (int k = row[t]; k < row[t + 1]; ++k) {
        const int nb = adjacent[k][0];
        if (top.patch[nb] >= 0) continue;
        top.patch[nb] = p;
        cls[nb] = static_cast<char>(cls[t] ^ adjacent[k][1]);
        queue.push_back(nb);
      }
    }
    const std::size_t class0 = queue.size() - class1;
    const char minor = class1 <= class0 ? 1 : 0;
    top.minority_count += std::min(class0, class1);
    for (int t : queue) top.minority[t] = cls[t] == minor ? 1 : 0;
  }
  return top;
}

}  // namespace tumble::geometry::detail

// Marching tetrahedra on the node values of an SdfGrid (see surface_export.hpp).
#include <cstdio>
#include <stdexcept>
#include <unordered_map>

#include "geometry/surface_export.hpp"
#include "io/atomic_file.hpp"

namespace tumble::geometry {
namespace {

// Corner c of a cell is (c & 1, c >> 1 & 1, c >> 2 & 1). The six Kuhn
// tetrahedra {0, a, a + b, 7} for the orderings of the axis bits a, b.
constexpr int kuhn[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                            {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

class Extractor {
 public:
  explicit Extractor(const SdfGrid& g) : g_(g), nodes_(static_cast<std::uint64_t>(grid_node_count(g.shape))) {}

  void cell(int i, int j, int k) {
    const GridShape& s = g_.shape;
    long long id[8];
    double v[8];
    int positive = 0;
    for (int c = 0; c < 8; ++c) {
      id[c] = grid_node_index(s, i + (c & 1), j + (c >> 1 & 1), k + (c >> 2 & 1));
      v[c] = g_.phi[id[c]];
      positive += v[c] > 0.0;
    }
    if (positive == 0 || positive == 8) return;
    for (const auto& t : kuhn) tetrahedron(t, id, v);
  }

  SurfaceMesh take() { return std::move(mesh_); }

 private:
  Eigen::Vector3d node_position(long long id) const {
    const GridShape& s = g_.shape;
    const long long i = id % s.n[0], j = (id / s.n[0]) % s.n[1], k = id / (static_cast<long long>(s.n[0]) * s.n[1]);
    return Eigen::Vector3d(s.origin[0] + s.spacing * i, s.origin[1] + s.spacing * j,
                           s.origin[2] + s.spacing * k);
  }

  // Vertex on the grid edge from node a (phi > 0) to node b (phi <= 0).
  int edge_vertex(long long a, long long b) {
    const std::uint64_t lo = static_cast<std::uint64_t>(std::min(a, b));
    const std::uint64_t hi = static_cast<std::uint64_t>(std::max(a, b));
    const std::uint64_t key = lo * nodes_ + hi;
    auto [it, fresh] = index_.try_emplace(key, static_cast<int>(mesh_.vertices.size()));
    if (fresh) {
      const double pa = g_.phi[a], pb = g_.phi[b];
      const double t = pa / (pa - pb);  // pa > 0 >= pb, so the denominator is > 0
      const Eigen::Vector3d xa = node_position(a), xb = node_position(b);
      mesh_.vertices.push_back(xa + t * (xb - xa));
    }
    return it->second;
  }

  void triangle(int a, int b, int c, const Eigen::Vector3d& towards_free) {
    const auto& p = mesh_.vertices;
    const Eigen::Vector3d n = (p[b] - p[a]).cross(p[c] - p[a]);
    if (n.dot(towards_free) < 0.0) std::swap(b, c);
    mesh_.triangles.push_back({a, b, c});
  }

  void tetrahedron(const int (&t)[4], const long long* id, const double* v) {
    int pos[4], neg[4], np = 0, nn = 0;
    for (int q = 0; q < 4; ++q) (v[t[q]] > 0.0 ? pos[np++] : neg[nn++]) = t[q];
    if (np == 0 || nn == 0) return;
    Eigen::Vector3d cp = Eigen::Vector3d::Zero(), cn = Eigen::Vector3d::Zero();
    for (int q = 0; q < np; ++q) cp += node_position(id[pos[q]]) / np;
    for (int q = 0; q < nn; ++q) cn += node_position(id[neg[q]]) / nn;
    const Eigen::Vector3d up = cp - cn;
    if (np == 1 || nn == 1) {
      // One corner alone on its side: a triangle across its three edges.
      const bool lone_pos = np == 1;
      const int lone = lone_pos ? pos[0] : neg[0];
      const int* others = lone_pos ? neg : pos;
      int e[3];
      for (int q = 0; q < 3; ++q)
        e[q] = lone_pos ? edge_vertex(id[lone], id[others[q]]) : edge_vertex(id[others[q]], id[lone]);
      triangle(e[0], e[1], e[2], up);
    } else {
      // Two and two: a quadrilateral a0-b0, a0-b1, a1-b1, a1-b0, split in two.
      const int e00 = edge_vertex(id[pos[0]], id[neg[0]]), e01 = edge_vertex(id[pos[0]], id[neg[1]]);
      const int e11 = edge_vertex(id[pos[1]], id[neg[1]]), e10 = edge_vertex(id[pos[1]], id[neg[0]]);
      triangle(e00, e01, e11, up);
      triangle(e00, e11, e10, up);
    }
  }

  const SdfGrid& g_;
  std::uint64_t nodes_;
  std::unordered_map<std::uint64_t, int> index_;
  SurfaceMesh mesh_;
};

}  // namespace

SurfaceMesh extract_zero_surface(const SdfGrid& g) {
  Extractor x(g);
  const GridShape& s = g.shape;
  for (int k = 0; k + 1 < s.n[2]; ++k)
    for (int j = 0; j + 1 < s.n[1]; ++j)
      for (int i = 0; i + 1 < s.n[0]; ++i) x.cell(i, j, k);
  return x.take();
}

double surface_area(const SurfaceMesh& m) {
  double a = 0.0;
  for (const auto& t : m.triangles)
    a += 0.5 * (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).norm();
  return a;
}

void write_surface_vtk(const SurfaceMesh& m, const std::string& path) {
  io::write_via_temporary(path, [&](const std::string& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + tmp);
    std::fprintf(f, "# vtk DataFile Version 3.0\ntumble phi = 0 surface (body frame, m)\nASCII\n"
                    "DATASET POLYDATA\nPOINTS %zu double\n", m.vertices.size());
    for (const auto& p : m.vertices) std::fprintf(f, "%.9g %.9g %.9g\n", p.x(), p.y(), p.z());
    std::fprintf(f, "POLYGONS %zu %zu\n", m.triangles.size(), 4 * m.triangles.size());
    for (const auto& t : m.triangles) std::fprintf(f, "3 %d %d %d\n", t[0], t[1], t[2]);
    const bool ok = !std::ferror(f);
    if (std::fclose(f) != 0 || !ok) throw std::runtime_error("write to " + tmp + " failed");
  });
}

void write_zero_surface_vtk(const SdfGrid& g, const std::string& path) {
  write_surface_vtk(extract_zero_surface(g), path);
}

}  // namespace tumble::geometry

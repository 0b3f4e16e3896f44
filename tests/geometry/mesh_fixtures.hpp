// Shared by the mesh tests: small closed meshes built in code (a cube, an
// icosphere) and writers for the three file forms read_mesh_file accepts,
// so the tests need no stored mesh files.
#pragma once
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <utility>

#include "geometry/stl_export.hpp"
#include "geometry/triangle_mesh.hpp"

namespace tumble::geometry::testing {

// Axis-aligned cube of half side `half` about `centre`: 8 vertices, 12
// triangles, counter-clockwise seen from outside.
inline TriangleMesh cube_mesh(const Eigen::Vector3d& centre, double half) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.push_back(centre + half * Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1));
  // Faces as quads (outward, counter-clockwise), split along a diagonal.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

// Icosahedron subdivided `levels` times (each triangle into four, new
// vertices pushed onto the sphere): 10 * 4^levels + 2 vertices, 20 * 4^levels
// triangles, outward, all vertices at distance `radius` from the origin.
inline TriangleMesh icosphere_mesh(double radius, int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  m.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  m.triangles = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (auto& v : m.vertices) v.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> middle;
    const auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      m.vertices.push_back((m.vertices[a] + m.vertices[b]).normalized());
      return middle[key] = static_cast<int>(m.vertices.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& f : m.triangles) {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    m.triangles = finer;
  }
  for (auto& v : m.vertices) v *= radius;
  // Outward: the icosahedron's face list above is counter-clockwise seen from outside.
  return m;
}

inline void write_ascii_stl(const TriangleMesh& m, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  std::fprintf(f, "solid test\n");
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d n =
        (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
    std::fprintf(f, "  facet normal %.17g %.17g %.17g\n    outer loop\n", n.x(), n.y(), n.z());
    for (int c : t)
      std::fprintf(f, "      vertex %.17g %.17g %.17g\n", m.vertices[c].x(), m.vertices[c].y(), m.vertices[c].z());
    std::fprintf(f, "    endloop\n  endfacet\n");
  }
  std::fprintf(f, "endsolid test\n");
  std::fclose(f);
}

inline void write_binary(const TriangleMesh& m, const std::string& path) {
  SurfaceMesh s;
  s.vertices = m.vertices;
  s.triangles = m.triangles;
  write_binary_stl(s, "mesh test", path);
}

// OBJ with shared vertices (1-based "f" lines); with `quads`, consecutive
// triangle pairs (the cube's faces) are written as one quad, which the
// reader must triangulate.
inline void write_obj(const TriangleMesh& m, const std::string& path, bool quads = false) {
  std::ofstream f(path);
  f.precision(17);
  f << "# tumble mesh test\no test\n";
  for (const auto& v : m.vertices) f << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (std::size_t k = 0; k < m.triangles.size(); ++k) {
    const auto& t = m.triangles[k];
    if (quads) {
      f << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << ' ' << m.triangles[k + 1][2] + 1 << '\n';
      ++k;
    } else {
      f << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    }
  }
}

}  // namespace tumble::geometry::testing

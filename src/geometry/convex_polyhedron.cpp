// Exact signed distance of a convex polyhedron, and the square frustum built
// on it (see solid.hpp for the argument why both sides are exact).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "geometry/solid.hpp"

namespace tumble::geometry {
namespace {

struct Edge {
  Eigen::Vector3d a;           // start vertex
  Eigen::Vector3d ab;          // end - start
  double inv_len2;             // 1 / |ab|^2
  Eigen::Vector3d inward;      // normal x ab: points into the face polygon
};

struct Face {
  Eigen::Vector3d n;  // outward unit normal
  double offset;      // plane: n . x = offset
  std::vector<Edge> edges;
};

double segment_distance(const Edge& e, const Eigen::Vector3d& p) {
  const double t = std::clamp((p - e.a).dot(e.ab) * e.inv_len2, 0.0, 1.0);
  return (p - (e.a + t * e.ab)).norm();
}

// Distance from p to the face polygon, given p's height s above its plane.
double face_distance(const Face& f, const Eigen::Vector3d& p, double s) {
  bool in_polygon = true;
  for (const Edge& e : f.edges)
    if (e.inward.dot(p - e.a) < 0.0) { in_polygon = false; break; }
  if (in_polygon) return s;
  double best = std::numeric_limits<double>::max();
  for (const Edge& e : f.edges) best = std::min(best, segment_distance(e, p));
  return best;
}

class ConvexPolyhedron final : public Solid {
 public:
  explicit ConvexPolyhedron(std::vector<Face> faces) : faces_(std::move(faces)) {}

  double distance(const Eigen::Vector3d& p) const override {
    double max_s = -std::numeric_limits<double>::max();
    for (const Face& f : faces_) max_s = std::max(max_s, f.n.dot(p) - f.offset);
    if (max_s <= 0.0) return max_s;
    // Outside: the nearest boundary point lies on a face whose plane p is
    // outside of; a face's plane height is a lower bound of its distance.
    double best = std::numeric_limits<double>::max();
    for (const Face& f : faces_) {
      const double s = f.n.dot(p) - f.offset;
      if (s > 0.0 && s < best) best = std::min(best, face_distance(f, p, s));
    }
    return best;
  }

 private:
  std::vector<Face> faces_;
};

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("geometry: convex polyhedron: " + what);
}

}  // namespace

SolidPtr make_convex_polyhedron(const std::vector<Eigen::Vector3d>& vertices,
                                const std::vector<std::vector<int>>& faces) {
  require(vertices.size() >= 4 && faces.size() >= 4, "needs at least 4 vertices and 4 faces");
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double scale = 0.0;
  for (const auto& v : vertices) {
    require(v.allFinite(), "vertices must be finite");
    centroid += v;
  }
  centroid /= static_cast<double>(vertices.size());
  for (const auto& v : vertices) scale = std::max(scale, (v - centroid).norm());
  require(scale > 0.0, "all vertices coincide");
  const double tol = 1e-9 * scale;

  std::vector<Face> out;
  for (std::size_t fi = 0; fi < faces.size(); ++fi) {
    std::vector<int> idx = faces[fi];
    const std::string which = "face " + std::to_string(fi);
    require(idx.size() >= 3, which + " has fewer than 3 vertices");
    for (int i : idx)
      require(i >= 0 && static_cast<std::size_t>(i) < vertices.size(), which + ": bad vertex index");
    // Newell's method: a robust normal for a planar polygon of any size
    // (Sutherland, Sproull, Schumacker 1974).
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const Eigen::Vector3d& a = vertices[idx[k]];
      const Eigen::Vector3d& b = vertices[idx[(k + 1) % idx.size()]];
      n += (a - centroid).cross(b - centroid);
    }
    const double nlen = n.norm();
    require(nlen > tol * scale, which + " is degenerate");
    n /= nlen;
    const Eigen::Vector3d& v0 = vertices[idx[0]];
    if (n.dot(centroid - v0) > 0.0) {
      n = -n;
      std::reverse(idx.begin(), idx.end());
    }
    Face f{n, n.dot(v0), {}};
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const Eigen::Vector3d& a = vertices[idx[k]];
      const Eigen::Vector3d& b = vertices[idx[(k + 1) % idx.size()]];
      require(std::abs(n.dot(a) - f.offset) <= tol, which + " is not planar");
      const Eigen::Vector3d ab = b - a;
      require(ab.norm() > tol, which + " has a zero-length edge");
      f.edges.push_back({a, ab, 1.0 / ab.squaredNorm(), n.cross(ab)});
    }
    for (const auto& v : vertices)
      require(n.dot(v) - f.offset <= tol, "not convex (a vertex lies outside " + which + ")");
    out.push_back(std::move(f));
  }
  return std::make_shared<ConvexPolyhedron>(std::move(out));
}

SolidPtr make_square_frustum(double z_low, double half_low, double z_high, double half_high) {
  if (!(std::isfinite(z_low) && std::isfinite(z_high) && z_low < z_high))
    throw InputError("geometry: square frustum: z_low must be below z_high");
  if (!(half_low > 0.0 && half_high > 0.0 && std::isfinite(half_low) && std::isfinite(half_high)))
    throw InputError("geometry: square frustum: half widths must be positive");
  std::vector<Eigen::Vector3d> v;
  for (const auto& [z, h] : {std::pair{z_low, half_low}, std::pair{z_high, half_high}}) {
    v.emplace_back(-h, -h, z);
    v.emplace_back(h, -h, z);
    v.emplace_back(h, h, z);
    v.emplace_back(-h, h, z);
  }
  const std::vector<std::vector<int>> faces = {
      {0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  return make_convex_polyhedron(v, faces);
}

}  // namespace tumble::geometry

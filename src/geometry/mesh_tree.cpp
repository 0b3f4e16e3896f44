// geometry/mesh_tree: the triangle hierarchy of a mesh solid (see the header).
#include "geometry/mesh_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <Eigen/Geometry>

namespace tumble::geometry::detail {
namespace {

constexpr int kLeafSize = 8;
// Barill et al. 2018 use beta = 2: a cluster counts as far when p is more
// than twice its radius from its centre. With the expansion to second order
// its error is then below 1 % of that cluster's own (small) solid angle,
// far below the 1/2 that the inside test has to resolve.
constexpr double kBeta = 2.0;
// Median splits halve every range, so the depth stays below log2(n) + 1.
constexpr int kStackSize = 128;
constexpr double kFourPi = 4.0 * 3.14159265358979323846;

double box_squared_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  double d2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double below = lo[a] - p[a], above = p[a] - hi[a];
    const double d = std::max({below, above, 0.0});
    d2 += d * d;
  }
  return d2;
}

}  // namespace

double squared_distance_to_triangle(const Eigen::Vector3d& p, const Triangle& t, const Eigen::Vector3d& n) {
  const Eigen::Vector3d& a = t[0];
  const Eigen::Vector3d& b = t[1];
  const Eigen::Vector3d& c = t[2];
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return ap.squaredNorm();  // vertex a
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return bp.squaredNorm();  // vertex b
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return (ap - (d1 / (d1 - d3)) * ab).squaredNorm();  // edge ab
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return cp.squaredNorm();  // vertex c
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return (ap - (d2 / (d2 - d6)) * ac).squaredNorm();  // edge ac
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)  // edge bc
    return (bp - ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b)).squaredNorm();
  const double h = n.dot(ap);  // face
  return h * h;
}

double solid_angle(const Eigen::Vector3d& p, const Triangle& t) {
  const Eigen::Vector3d a = t[0] - p, b = t[1] - p, c = t[2] - p;
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double num = a.dot(b.cross(c));
  const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(num, den);
}

MeshTree::MeshTree(std::vector<Triangle> triangles) : triangles_(std::move(triangles)) {
  std::vector<Eigen::Vector3d> centroids(triangles_.size());
  for (std::size_t k = 0; k < triangles_.size(); ++k)
    centroids[k] = (triangles_[k][0] + triangles_[k][1] + triangles_[k][2]) / 3.0;
  nodes_.reserve(triangles_.size() + 1);
  far_.reserve(triangles_.size() + 1);
  if (!triangles_.empty()) build(0, static_cast<int>(triangles_.size()), centroids);
  normals_.resize(triangles_.size());
  for (std::size_t k = 0; k < triangles_.size(); ++k)
    normals_[k] = (triangles_[k][1] - triangles_[k][0]).cross(triangles_[k][2] - triangles_[k][0]).normalized();
}

// Builds the node of triangles [first, first + count) and its subtree in
// pre-order; sorts those triangles (and their centroids) into place.
int MeshTree::build(int first, int count, std::vector<Eigen::Vector3d>& centroids) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  far_.emplace_back();
  Node node;
  Expansion ex;
  node.lo = node.hi = triangles_[first][0];
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  Eigen::Vector3d clo = centroids[first], chi = centroids[first];
  double area = 0.0;
  ex.area_normal.setZero();
  for (int k = first; k < first + count; ++k) {
    for (const auto& v : triangles_[k]) {
      node.lo = node.lo.cwiseMin(v);
      node.hi = node.hi.cwiseMax(v);
    }
    const Eigen::Vector3d an = 0.5 * (triangles_[k][1] - triangles_[k][0]).cross(triangles_[k][2] - triangles_[k][0]);
    ex.area_normal += an;
    area += an.norm();
    weighted += an.norm() * centroids[k];
    clo = clo.cwiseMin(centroids[k]);
    chi = chi.cwiseMax(centroids[k]);
  }
  ex.centre = weighted / area;
  ex.m1.setZero();
  for (auto& t : ex.m2) t.setZero();
  for (int k = first; k < first + count; ++k) {
    const Eigen::Vector3d an = 0.5 * (triangles_[k][1] - triangles_[k][0]).cross(triangles_[k][2] - triangles_[k][0]);
    ex.m1 += an * (centroids[k] - ex.centre).transpose();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    for (const auto& v : triangles_[k]) {
      const Eigen::Vector3d d = v - ex.centre;
      sum += d;
      second += d * d.transpose();
      ex.radius = std::max(ex.radius, d.norm());
    }
    second = (second + sum * sum.transpose()) / 12.0;
    for (int j = 0; j < 3; ++j) ex.m2[j] += an[j] * second;
  }
  ex.m1_trace = ex.m1.trace();
  for (int l = 0; l < 3; ++l) {
    ex.m2_jjl[l] = ex.m2[0](0, l) + ex.m2[1](1, l) + ex.m2[2](2, l);
    ex.m2_jkk[l] = ex.m2[l].trace();
  }
  far_[index] = ex;

  if (count <= kLeafSize) {
    node.first = first;
    node.count = count;
    nodes_[index] = node;
    return index;
  }
  // Median split along the longest side of the centroids' box.
  const Eigen::Vector3d extent = chi - clo;
  const int axis = static_cast<int>(std::max_element(extent.data(), extent.data() + 3) - extent.data());
  std::vector<int> order(count);
  std::iota(order.begin(), order.end(), first);
  const int half = count / 2;
  std::nth_element(order.begin(), order.begin() + half, order.end(),
                   [&](int a, int b) { return centroids[a][axis] < centroids[b][axis]; });
  std::vector<Triangle> tri(count);
  std::vector<Eigen::Vector3d> cen(count);
  for (int k = 0; k < count; ++k) {
    tri[k] = triangles_[order[k]];
    cen[k] = centroids[order[k]];
  }
  std::copy(tri.begin(), tri.end(), triangles_.begin() + first);
  std::copy(cen.begin(), cen.end(), centroids.begin() + first);
  build(first, half, centroids);
  node.right = build(first + half, count - half, centroids);
  nodes_[index] = node;
  return index;
}

double MeshTree::squared_distance(const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return best;
  struct Entry {
    int node;
    double d2;
  };
  Entry stack[kStackSize];
  int top = 0;
  stack[top++] = {0, box_squared_distance(p, nodes_[0].lo, nodes_[0].hi)};
  while (top > 0) {
    const Entry e = stack[--top];
    if (e.d2 >= best) continue;
    const Node& n = nodes_[e.node];
    if (n.right < 0) {
      for (int k = n.first; k < n.first + n.count; ++k) {
        // The plane's distance is a lower bound and costs one dot product;
        // where many triangles are about equally far (inside a tessellated
        // sphere or cylinder) it spares most of the exact ones.
        const double h = normals_[k].dot(p - triangles_[k][0]);
        if (h * h < best) best = std::min(best, squared_distance_to_triangle(p, triangles_[k], normals_[k]));
      }
      continue;
    }
    Entry near{e.node + 1, box_squared_distance(p, nodes_[e.node + 1].lo, nodes_[e.node + 1].hi)};
    Entry far{n.right, box_squared_distance(p, nodes_[n.right].lo, nodes_[n.right].hi)};
    if (far.d2 < near.d2) std::swap(near, far);
    // The nearer child is searched first: it most often holds the answer
    // and its distance then prunes the farther one.
    if (far.d2 < best) stack[top++] = far;
    if (near.d2 < best) stack[top++] = near;
  }
  return best;
}

double MeshTree::winding_number(const Eigen::Vector3d& p) const {
  double omega = 0.0;
  if (nodes_.empty()) return 0.0;
  int stack[kStackSize];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const int i = stack[--top];
    const Expansion& ex = far_[i];
    const Eigen::Vector3d r = ex.centre - p;
    const double r2 = r.squaredNorm();
    if (r2 > kBeta * kBeta * ex.radius * ex.radius) {
      const double inv_r2 = 1.0 / r2, inv_r3 = inv_r2 / std::sqrt(r2);
      const double order0 = r.dot(ex.area_normal);
      const double order1 = ex.m1_trace - 3.0 * r.dot(ex.m1 * r) * inv_r2;
      double cubic = 0.0;
      for (int j = 0; j < 3; ++j) cubic += r[j] * r.dot(ex.m2[j] * r);
      const double order2 =
          0.5 * inv_r2 * (-3.0 * (2.0 * ex.m2_jjl.dot(r) + ex.m2_jkk.dot(r)) + 15.0 * cubic * inv_r2);
      omega += (order0 + order1 + order2) * inv_r3;
      continue;
    }
    const Node& n = nodes_[i];
    if (n.right < 0) {
      for (int k = n.first; k < n.first + n.count; ++k) omega += solid_angle(p, triangles_[k]);
    } else {
      stack[top++] = i + 1;
      stack[top++] = n.right;
    }
  }
  return omega / kFourPi;
}

}  // namespace tumble::geometry::detail

// geometry/mesh_tree: a bounding-volume hierarchy over triangles for the two
// queries of a mesh solid (mesh_solid.hpp): the exact distance to the
// nearest triangle, and the generalised winding number. Host only; internal
// to the mesh module (namespace detail); const queries are thread-safe.
#pragma once
#include <array>
#include <vector>

#include <Eigen/Core>

namespace tumble::geometry::detail {

using Triangle = std::array<Eigen::Vector3d, 3>;

// Squared distance from p to the closest point of triangle abc (non-zero
// area): the Voronoi-region walk of Ericson, "Real-Time Collision Detection"
// (2005), sec. 5.1.5. In the face region the distance is taken from the
// plane (unit normal n), which keeps full relative precision close to it.
double squared_distance_to_triangle(const Eigen::Vector3d& p, const Triangle& t, const Eigen::Vector3d& n);

// Solid angle (sr) of triangle abc seen from p, positive when p lies on the
// side opposite to (b - a) x (c - a): Van Oosterom and Strackee (1983), "The
// solid angle of a plane triangle", IEEE Trans. Biomed. Eng. 30(2), eq. 8:
// tan(omega / 2) = a.(b x c) / (|a||b||c| + (a.b)|c| + (a.c)|b| + (b.c)|a|)
// with a, b, c the corners relative to p. atan2 gives the full (-2 pi, 2 pi).
double solid_angle(const Eigen::Vector3d& p, const Triangle& t);

class MeshTree {
 public:
  // Triangles of non-zero area (the caller drops degenerate ones); their
  // orientation is used as given.
  explicit MeshTree(std::vector<Triangle> triangles);

  double squared_distance(const Eigen::Vector3d& p) const;

  // Generalised winding number (Jacobson, Kavan and Sorkine-Hornung 2013):
  // sum of the triangles' solid angles / (4 pi); 1 inside a closed outward
  // surface, 0 outside. Evaluated as Barill et al. (2018), "Fast winding
  // numbers for soups and clouds", sec. 3-4: a node whose triangles all lie
  // within `radius` of its area-weighted centroid c, seen from farther than
  // beta * radius, contributes through the Taylor expansion about x = c of
  // the solid angle  int n.g(x - p) dA,  g(y) = y / |y|^3,  with r = c - p
  // and d = x - c:
  //   order 0 (dipole)  N.g(r),                      N_j = int n_j dA
  //   order 1           dg_j/dy_k (r) M_jk,          M_jk = int n_j d_k dA
  //   order 2           1/2 d2g_j/dy_k dy_l (r) T_jkl, T_jkl = int n_j d_k d_l dA
  // with dg_j/dy_k = delta_jk / |y|^3 - 3 y_j y_k / |y|^5 and
  // d2g_j/dy_k dy_l = -3 (delta_jk y_l + delta_jl y_k + delta_kl y_j) / |y|^5
  // + 15 y_j y_k y_l / |y|^7. Over a flat triangle n is constant and
  // int d d^T dA = A/12 (sum_i d_i d_i^T + (sum_i d_i)(sum_i d_i)^T) (corners
  // d_i), so the moments are exact sums. All three orders are kept: on a
  // nearly flat patch the first-order term almost vanishes and the second
  // is the leading error of the dipole (measured: 6 % of a patch's solid
  // angle at beta = 2 with orders 0-1, 0.6 % with 0-2).
  // Near nodes are opened, down to the exact triangles.
  double winding_number(const Eigen::Vector3d& p) const;

  std::size_t size() const { return triangles_.size(); }

 private:
  struct Node {
    Eigen::Vector3d lo, hi;           // bounding box
    int first = 0, count = 0;         // leaf: triangles [first, first + count)
    int right = -1;                   // inner node: right child; left is the next node
  };
  // A node's far field (see winding_number), apart from the boxes so that
  // the distance walk reads less memory.
  struct Expansion {
    Eigen::Vector3d centre;           // c: area-weighted centroid, m
    double radius = 0;                // farthest corner from c, m
    Eigen::Vector3d area_normal;      // N, m^2
    Eigen::Matrix3d m1;               // M, m^3
    double m1_trace = 0;
    std::array<Eigen::Matrix3d, 3> m2;  // T_j.. for j = x, y, z, m^4
    Eigen::Vector3d m2_jjl, m2_jkk;   // sum_j T_jjl and sum_k T_jkk
  };
  int build(int first, int count, std::vector<Eigen::Vector3d>& centroids);

  std::vector<Triangle> triangles_;
  std::vector<Eigen::Vector3d> normals_;  // unit
  std::vector<Node> nodes_;
  std::vector<Expansion> far_;  // one per node
};

}  // namespace tumble::geometry::detail

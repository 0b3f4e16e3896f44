// geometry/body_clearance: a body's surface against the turning vessel's
// walls (body_clearance.hpp).
#include "geometry/body_clearance.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace tumble::geometry {

std::vector<Eigen::Vector3d> surface_samples(const TriangleMesh& mesh, double spacing) {
  std::vector<Eigen::Vector3d> out(mesh.vertices.begin(), mesh.vertices.end());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    if ((b - a).cross(c - a).norm() == 0.0) continue;
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    // Guarded against a spacing of 0 and an absurd count: 1e4 steps an edge.
    const double steps = spacing > 0.0 ? std::ceil(longest / spacing) : 1.0;
    const int n = static_cast<int>(std::min(std::max(steps, 1.0), 1e4));
    out.push_back((a + b + c) / 3.0);
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        if ((i == 0 && j == 0) || i == n || j == n) continue;  // the corners: vertices, already in
        out.push_back(a + (static_cast<double>(i) / n) * (b - a) + (static_cast<double>(j) / n) * (c - a));
      }
  }
  return out;
}

namespace {

// The vessel's distance at q, and whether q lies in its grid's node box.
// Beyond the box (outside the vessel: the box covers it with a margin) the
// value is the nearest box point's, made no larger than minus the distance
// to the box, so that such a point always counts as in the walls.
ClearanceSample measure(const SdfGrid& vessel, const Eigen::Vector3d& q) {
  ClearanceSample s;
  const GridSample g = sample(vessel, q);
  s.phi = g.phi;
  s.in_grid = g.inside;
  if (!g.inside) {
    double outside = 0.0;
    for (int a = 0; a < 3; ++a) {
      const double lo = vessel.shape.origin[a], hi = lo + vessel.shape.spacing * (vessel.shape.n[a] - 1);
      const double d = std::max({lo - q[a], q[a] - hi, 0.0});
      outside += d * d;
    }
    s.phi = std::min(g.phi, 0.0) - std::sqrt(outside);
  }
  s.in_vessel = q;
  return s;
}

}  // namespace

Clearance vessel_clearance(const SdfGrid& vessel, const std::vector<Eigen::Vector3d>& points,
                           const Eigen::Vector3d& axis, const Eigen::Vector3d& centre, double step, bool full_turn) {
  const Eigen::Vector3d k = axis.normalized();
  const long n = static_cast<long>(points.size());
  // A sample with its place in the sweep (point, step along its circle):
  // equal distances go to the earlier one, so the result is the same on any
  // number of threads.
  struct Ranked {
    ClearanceSample s;
    long point = -1, turn = 0;
  };
  const auto before = [](const Ranked& a, const Ranked& b) {
    return b.point < 0 || a.point < b.point || (a.point == b.point && a.turn < b.turn);
  };
  const auto nearer = [&](const Ranked& a, const Ranked& b) {  // a nearer the walls than b
    return b.point < 0 || a.s.phi < b.s.phi || (a.s.phi == b.s.phi && before(a, b));
  };
  const auto freer = [&](const Ranked& a, const Ranked& b) {
    return b.point < 0 || a.s.phi > b.s.phi || (a.s.phi == b.s.phi && before(a, b));
  };
  Ranked least, greatest;
  std::size_t total = 0;
#pragma omp parallel
  {
    Ranked mine_least, mine_greatest;
    std::size_t count = 0;
#pragma omp for schedule(dynamic, 64)
    for (long i = 0; i < n; ++i) {
      const Eigen::Vector3d v = points[i] - centre;
      const double radius = (v - k * k.dot(v)).norm();
      // Each point at its own step, so that it moves at most `step` along its
      // circle between two samples (a point on the axis needs one).
      const double turns = full_turn && step > 0.0 ? std::ceil(2.0 * M_PI * radius / step) : 1.0;
      const long m = static_cast<long>(std::max(turns, 1.0));
      for (long t = 0; t < m; ++t) {
        const double angle = 2.0 * M_PI * static_cast<double>(t) / static_cast<double>(m);
        // A lab point p is at R(angle)^T (p - c) + c in the vessel frame.
        Ranked here{measure(vessel, centre + Eigen::AngleAxisd(-angle, k) * v), i, t};
        here.s.angle = angle;
        here.s.point = points[i];
        ++count;
        if (nearer(here, mine_least)) mine_least = here;
        if (freer(here, mine_greatest)) mine_greatest = here;
      }
    }
#pragma omp critical(tumble_body_clearance)
    {
      total += count;
      if (mine_least.point >= 0 && nearer(mine_least, least)) least = mine_least;
      if (mine_greatest.point >= 0 && freer(mine_greatest, greatest)) greatest = mine_greatest;
    }
  }
  Clearance result;
  result.least = least.s;
  result.greatest = greatest.s;
  result.samples = total;
  return result;
}

}  // namespace tumble::geometry

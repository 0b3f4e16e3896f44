// The grid against the exact solid: interpolated distance and gradient near
// the walls, and the sampling arithmetic on fields it must reproduce.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>

#include "geometry_fixtures.hpp"

using namespace tumble::geometry;
using namespace tumble::geometry::testing;
using V = Eigen::Vector3d;

namespace {

double angle_between(const V& a, const V& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

V node_position(const GridShape& s, int i, int j, int k) {
  return V(s.origin[0] + s.spacing * i, s.origin[1] + s.spacing * j, s.origin[2] + s.spacing * k);
}

struct Accuracy {
  int points = 0, regular = 0;
  double max_dphi_regular = 0, max_angle_regular = 0, max_dphi = 0, max_angle = 0;
};

constexpr double deg = M_PI / 180.0;
// "Regular": the exact gradient turns by at most this much over the 4^3
// nodes the interpolated central differences read. Elsewhere the point is
// within ~2 h of an edge, where the distance has a kink.
constexpr double regular_spread = 20.0 * deg;

// Random points of the free volume within `shell` of the solid.
Accuracy compare(const Solid& solid, const SdfGrid& g, const BoundingBox& box, double shell, int count) {
  const GridShape& s = g.shape;
  const double h = s.spacing, step = 1e-7;
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> ux(box.lo.x(), box.hi.x()), uy(box.lo.y(), box.hi.y()),
      uz(box.lo.z(), box.hi.z());
  Accuracy a;
  while (a.points < count) {
    const V p(ux(rng), uy(rng), uz(rng));
    const double exact = solid.distance(p);
    if (!(exact > 0.0 && exact < shell)) continue;
    ++a.points;
    const GridSample gs = sample(g, p);
    REQUIRE(gs.inside);
    const V gexact = numerical_gradient(solid, p, step);
    const V ggrid(gs.gradient.x, gs.gradient.y, gs.gradient.z);
    const double dphi = std::abs(gs.phi - exact), ang = angle_between(ggrid, gexact);

    int c[3];
    double t[3];
    for (int ax = 0; ax < 3; ++ax) {
      const double u = (p[ax] - s.origin[ax]) / h;
      c[ax] = static_cast<int>(std::floor(u));
      t[ax] = u - c[ax];
      REQUIRE(c[ax] >= 1);
      REQUIRE(c[ax] + 2 <= s.n[ax] - 1);
    }
    // Interpolation weights sum to 1 and the distance is 1-Lipschitz, so
    // |I phi(p) - phi(p)| <= sum_c w_c |x_c - p| for any point.
    double lipschitz = 0.0, spread = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
      const int d[3] = {corner & 1, corner >> 1 & 1, corner >> 2 & 1};
      const double w = (d[0] ? t[0] : 1 - t[0]) * (d[1] ? t[1] : 1 - t[1]) * (d[2] ? t[2] : 1 - t[2]);
      lipschitz += w * (node_position(s, c[0] + d[0], c[1] + d[1], c[2] + d[2]) - p).norm();
    }
    for (int k = -1; k <= 2; ++k)
      for (int j = -1; j <= 2; ++j)
        for (int i = -1; i <= 2; ++i)
          spread = std::max(spread, angle_between(numerical_gradient(solid, node_position(s, c[0] + i, c[1] + j, c[2] + k), step), gexact));
    CHECK(dphi <= lipschitz + 1e-12);
    a.max_dphi = std::max(a.max_dphi, dphi);
    a.max_angle = std::max(a.max_angle, ang);
    if (spread <= regular_spread) {
      ++a.regular;
      a.max_dphi_regular = std::max(a.max_dphi_regular, dphi);
      a.max_angle_regular = std::max(a.max_angle_regular, ang);
      // Accuracy targets where the distance is smooth over the stencil.
      CHECK(dphi < 0.05 * h);
      CHECK(ang < 3.0 * deg);
    }
  }
  return a;
}

void report(const char* what, const Accuracy& a, double h) {
  std::printf("[geometry] %s: %d points within 2 mm of the walls, %d regular; regular max |dphi| = "
              "%.2e h, max angle %.2f deg; all points max |dphi| = %.3f h, max angle %.1f deg\n",
              what, a.points, a.regular, a.max_dphi_regular / h, a.max_angle_regular / deg,
              a.max_dphi / h, a.max_angle / deg);
}

}  // namespace

TEST_CASE("tote grid distance and normal match the exact walls near the walls", "[geometry]") {
  const ToteParams t;
  const auto walls = make_tote_walls(t);
  const Accuracy a = compare(*walls, tote_grid_1mm(), tote_bounds(t), 2e-3, 3000);
  report("tote 1 mm", a, 1e-3);
  // Edges (kinks of the distance) fill a band of ~2 h along 3.6 m of edge,
  // a small part of the 0.34 m^2 wall shell: most points must be regular.
  CHECK(a.regular > a.points / 2);
}

TEST_CASE("baffle grid distance and normal match the exact baffle near its surface", "[geometry]") {
  const BaffleParams b;
  const auto baffle = make_baffle(b);
  const Accuracy a = compare(*baffle, baffle_grid_1mm(), expanded(baffle_bounds(b), 2e-3), 2e-3, 3000);
  report("baffle 1 mm", a, 1e-3);
  CHECK(a.regular > a.points / 2);
}

TEST_CASE("grid sampling reproduces a linear field exactly, inside and clamped outside", "[geometry]") {
  // phi = g . x + c is trilinear, and its central differences are exact, so
  // both gradient paths must return g.
  GridShape s{{-0.1, 0.2, -0.3}, 0.01, {7, 5, 6}};
  const V gvec(0.3, -0.8, 0.52);
  std::vector<double> phi(static_cast<std::size_t>(grid_node_count(s)));
  for (int k = 0; k < s.n[2]; ++k)
    for (int j = 0; j < s.n[1]; ++j)
      for (int i = 0; i < s.n[0]; ++i)
        phi[grid_node_index(s, i, j, k)] = gvec.dot(node_position(s, i, j, k)) + 0.01;
  const std::vector<double> grad = node_gradients(s, phi);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    const V p = node_position(s, 0, 0, 0) +
                V(u(rng) * 6 * s.spacing, u(rng) * 4 * s.spacing, u(rng) * 5 * s.spacing);
    for (const double* gp : {grad.data(), static_cast<const double*>(nullptr)}) {
      const GridSample gs = sample_grid(s, phi.data(), gp, {p.x(), p.y(), p.z()});
      CHECK(gs.inside);
      CHECK(std::abs(gs.phi - (gvec.dot(p) + 0.01)) < 1e-15);
      CHECK((V(gs.gradient.x, gs.gradient.y, gs.gradient.z) - gvec).norm() < 1e-12);
    }
  }
  // Outside the node box: flagged, finite, the value at the nearest box point.
  const V corner = node_position(s, 6, 0, 5);
  const GridSample far = sample_grid(s, phi.data(), grad.data(), {1e200, -1e200, 0.5});
  CHECK_FALSE(far.inside);
  CHECK(std::abs(far.phi - (gvec.dot(corner) + 0.01)) < 1e-15);
  CHECK(std::isfinite(far.gradient.x + far.gradient.y + far.gradient.z));
}

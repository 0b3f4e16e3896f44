// Edge and corner contacts of the vessel (issue 10, item 5), with the tote's
// walls as its 10 exact face planes (`[blender] vessel_walls = "planes"`),
// on every backend, against closed forms:
//  - a sphere pressed into the 90-degree edge between a bin wall and the lid,
//    and into the corner of two bin walls and the lid, at rest: the force is
//    the sum of the face contacts, each the Hertz force (4/3) Y* sqrt(R)
//    delta^1.5 along its own face normal (no velocity, so no damping and no
//    tangential force);
//  - a sphere moved down a bin wall across the bin/hopper junction (an
//    obtuse edge) at a fixed clearance: at every position the force is the
//    sum of the face contacts, and it changes smoothly (no jump where the
//    nearest face changes);
//  - a sphere on a flat face far from any edge feels that face alone (no
//    double counting).
// The same cases with the vessel as one signed-distance grid print what the
// grid gives (one contact, the nearest face): the numbers before the change.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "integration/simulation.hpp"
#include "support/scenarios.hpp"
#include "support/tote_world.hpp"
#include "tumble/backend_list.hpp"
#include "support/precision.hpp"

using namespace tumble;

namespace {

constexpr double r = 0.005;  // a 10 mm bead

double y_star() {
  const laws::Material m = test::soft_glass();
  return 0.5 * m.youngs_modulus / (1 - m.poisson_ratio * m.poisson_ratio);  // same material both sides
}

double hertz(double overlap) { return overlap > 0 ? 4.0 / 3.0 * y_star() * std::sqrt(r) * std::pow(overlap, 1.5) : 0.0; }

// The force the exact faces give a sphere at rest at x (body frame = lab
// frame, the body not turned): the sum over the faces it overlaps.
const std::vector<WallInput>& plane_walls() {
  static const std::vector<WallInput> walls = test::tote_plane_walls();
  return walls;
}

Vec3 closed_form_force(Vec3 x) {
  Vec3 f{0, 0, 0};
  for (const WallInput& w : plane_walls()) {
    const double phi = dot(x - w.spec.point, w.spec.normal);
    f += hertz(r - phi) * w.spec.normal;  // pushes along the inward normal
  }
  return f;
}

template <class Space>
Vec3 force_on(const std::vector<WallInput>& walls, Vec3 x) {
  Simulation<Space> sim(test::still_sphere_model(walls, x, r, 2e-5));  // forces evaluated at construction
  const HostParticles h = sim.download();
  return {h.force[0], h.force[1], h.force[2]};
}

void check_close(Vec3 got, Vec3 want, const char* what) {
  INFO(what << ": got (" << got.x << ", " << got.y << ", " << got.z << "), want (" << want.x << ", " << want.y
            << ", " << want.z << ")");
  CHECK(norm(got - want) <= test::state_tolerance(1e-10) * norm(want));
}

const std::vector<WallInput>& grid_walls() {
  static const std::vector<WallInput> walls = test::tote_world(1, 2 * r, false, 10.0, 0.002).model.walls;
  return walls;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("a sphere in an edge and in a corner of the tote feels every face it touches", "[physics]",
                        tumble::EnabledBackends) {
  const test::ToteSize t = test::tote_size();
  const double d1 = 2e-4, d2 = 1e-4, d3 = 1.5e-4;
  const auto& planes = plane_walls();
  REQUIRE(planes.size() == 10);

  // Edge: bin wall x = +w and the lid z = H.
  const Vec3 edge{t.half_width - r + d1, 0.0, t.bin_height - r + d2};
  const Vec3 f_edge = force_on<TestType>(planes, edge);
  const Vec3 want_edge{-hertz(d1), 0.0, -hertz(d2)};
  check_close(closed_form_force(edge), want_edge, "closed form of the edge");
  check_close(f_edge, want_edge, "edge");

  // Corner: bin walls x = +w and y = +w and the lid.
  const Vec3 corner{t.half_width - r + d1, t.half_width - r + d2, t.bin_height - r + d3};
  const Vec3 f_corner = force_on<TestType>(planes, corner);
  const Vec3 want_corner{-hertz(d1), -hertz(d2), -hertz(d3)};
  check_close(f_corner, want_corner, "corner");

  // A flat face far from its edges: that face alone.
  const Vec3 flat{0.0, 0.0, t.bin_height - r + d2};
  check_close(force_on<TestType>(planes, flat), Vec3{0.0, 0.0, -hertz(d2)}, "flat lid");

  // Before: the vessel as one signed-distance grid (2 mm) sees one face.
  const Vec3 g_edge = force_on<TestType>(grid_walls(), edge);
  const Vec3 g_corner = force_on<TestType>(grid_walls(), corner);
  std::printf("edge force: planes (%.4g, %.4g, %.4g) N, grid (%.4g, %.4g, %.4g) N; corner: planes |F| %.4g N, "
              "grid |F| %.4g N\n",
              f_edge.x, f_edge.y, f_edge.z, g_edge.x, g_edge.y, g_edge.z, norm(f_corner), norm(g_corner));
}

TEMPLATE_LIST_TEST_CASE("a sphere moved across the bin/hopper junction feels a force without jumps", "[physics]",
                        tumble::EnabledBackends) {
  const test::ToteSize t = test::tote_size();
  const auto& planes = plane_walls();
  // The hopper wall x = a + (w - a) (z + H_h) / H_h below z = 0 leans
  // inwards; its inward normal, and the centre of a sphere at clearance
  // r - delta from it.
  const double slope = (t.half_width - t.outlet_half_width) / t.hopper_height;
  const double delta = 1e-4;
  // The path: down the bin wall at clearance r - delta, then along the
  // hopper wall at the same clearance; the two offset lines meet on the
  // bisector of the edge, where the sphere touches both faces.
  const int samples = 120;  // each sample builds a Simulation (about 0.3 s)
  Vec3 previous{0, 0, 0};
  double worst_jump = 0.0, largest = 0.0;
  double grid_worst_turn = 0.0;
  Vec3 grid_previous{0, 0, 0};
  for (int s = 0; s <= samples; ++s) {
    // 2.5 mm to 0.3 mm above the junction, in 0.018 mm steps: the sphere
    // touches the bin wall alone, then both faces around z = +1.3 mm, then
    // the hopper wall alone
    const double z = 0.0025 - 0.0022 * s / samples;
    const double x_bin = t.half_width - (r - delta);
    // on the hopper side: the point at distance r - delta inside the hopper plane at this z
    const double x_wall = t.half_width + slope * z;  // the hopper plane's x at height z (z < 0)
    const double x_hop = x_wall - (r - delta) * std::sqrt(1 + slope * slope);
    const Vec3 x{std::min(x_bin, x_hop), 0.0, z};
    const Vec3 f = force_on<TestType>(planes, x);
    check_close(f, closed_form_force(x), "on the path");
    if (s > 0) worst_jump = std::max(worst_jump, norm(f - previous));
    largest = std::max(largest, norm(f));
    previous = f;
    if (s % 24 == 0) {  // the grid (a large upload per simulation) every 0.44 mm
      const Vec3 g = force_on<TestType>(grid_walls(), x);
      if (s > 0 && norm(g) > 0 && norm(grid_previous) > 0)
        grid_worst_turn = std::max(grid_worst_turn, std::acos(std::clamp(dot(g, grid_previous) / (norm(g) * norm(grid_previous)), -1.0, 1.0)));
      grid_previous = g;
    }
  }
  INFO("largest force " << largest << " N, largest change between neighbouring samples " << worst_jump << " N");
  // Continuity: each face's force (4/3) Y* sqrt(R) delta^1.5 changes by at
  // most 2 Y* sqrt(R) sqrt(delta) h when the centre moves by h (|d delta| <= h),
  // and at most two faces are touched here, each with delta <= 1.5 delta_0
  // on this path. A switch of face (the grid's nearest-face contact) would
  // turn the force by the edge angle (about 30 degrees), a change of about
  // half its size: 0.1 N here against this bound of about 0.07 N.
  const double h = 0.0022 / samples;
  const double bound = 2 * 2 * y_star() * std::sqrt(r) * std::sqrt(1.5 * delta) * h;
  INFO("continuity bound " << bound << " N per step");
  CHECK(largest > 0.0);
  CHECK(worst_jump <= bound);
  CHECK(bound < 0.5 * largest);
  std::printf("junction path: planes largest step %.3g of |F|; grid (2 mm): largest turn of the force per 0.44 mm %.3g deg\n",
              worst_jump / largest, grid_worst_turn * 180.0 / M_PI);
}

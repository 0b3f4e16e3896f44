// The baffle as exact solids (`[baffle] walls = "solids"`, issue 10, item
// 5), on every backend, against the host geometry (the distances and
// normals of geometry::make_plate and make_cylinder, the solids make_baffle
// is the union of). At rest, the force on a 4 mm bead is the sum of its
// contacts, each the Hertz force (4/3) Y* sqrt(R) delta^1.5 along the
// normal of its own part:
//  - in the junction of a blade and the shaft (a two-bladed baffle: with
//    five blades 72 degrees apart a 4 mm bead cannot reach the shaft at a
//    blade's root without entering the next blade): both surfaces;
//  - in the wedge of two neighbouring blades of the default five: both;
//  - on a blade's flat face far from the shaft: that blade alone.
// The baffle as one signed-distance grid (2 mm) is printed beside: one
// contact, the nearest surface.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "integration/simulation.hpp"
#include "support/scenarios.hpp"
#include "support/tote_world.hpp"
#include "tumble/backend_list.hpp"
#include "support/precision.hpp"

using namespace tumble;

namespace {

constexpr double r = 0.002;  // a 4 mm bead, the study's

double hertz(double overlap) {
  const laws::Material m = test::soft_glass();
  const double y_star = 0.5 * m.youngs_modulus / (1 - m.poisson_ratio * m.poisson_ratio);  // same material both sides
  return overlap > 0 ? 4.0 / 3.0 * y_star * std::sqrt(r) * std::pow(overlap, 1.5) : 0.0;
}

template <class Space>
Vec3 force_on(const std::vector<WallInput>& walls, Vec3 x) {
  Simulation<Space> sim(test::still_sphere_model(walls, x, r, 1e-5));  // forces evaluated at construction
  const HostParticles h = sim.download();
  return {h.force[0], h.force[1], h.force[2]};
}

// The closed form; `touched` the parts the bead overlaps. The centre must
// be in free space (a bead inside a part is no contact to check).
Vec3 closed_form_force(Vec3 x, int blades, int& touched) {
  Vec3 f{0, 0, 0};
  touched = 0;
  for (const test::PartDistance& p : test::baffle_part_distances(x, blades)) {
    REQUIRE(p.distance > 0.0);
    if (r - p.distance > 0) ++touched;
    f += hertz(r - p.distance) * p.normal;
  }
  return f;
}

void check_close(Vec3 got, Vec3 want, const char* what) {
  INFO(what << ": got (" << got.x << ", " << got.y << ", " << got.z << ") N, want (" << want.x << ", " << want.y
            << ", " << want.z << ") N");
  // The closed form's normals are central differences (step 1e-7 m) of
  // exact distances: good to about 1e-9 relative; the device's are exact.
  CHECK(norm(got - want) <= 1e-6 * norm(want));
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("a bead in a blade/shaft junction and between two blades feels both surfaces", "[physics]",
                        tumble::EnabledBackends) {
  // The shaft along x at z = 0.0775, radius 5 mm; blade 0 points along +z,
  // 6 mm thick (its faces y = +-3 mm).
  const double z_axis = 0.0775, shaft_r = 0.005, half_t = 0.003;

  // Junction (two blades, 0 and 180 degrees): 0.1 mm into blade 0's +y
  // face and 0.2 mm into the shaft.
  const auto two = test::baffle_solid_walls(2);
  REQUIRE(two.size() == 3);
  const double y = half_t + r - 1e-4, rho = shaft_r + r - 2e-4;
  const Vec3 junction{0.01, y, z_axis + std::sqrt(rho * rho - y * y)};
  int touched = 0;
  const Vec3 want_junction = closed_form_force(junction, 2, touched);
  REQUIRE(touched == 2);
  const Vec3 f_junction = force_on<TestType>(two, junction);
  check_close(f_junction, want_junction, "blade/shaft junction");

  // Wedge of blades 0 and 4 (at -72 degrees about x, towards +y): on the
  // bisector, 36 degrees from +z, 0.1 mm into each blade's face.
  const auto five = test::baffle_solid_walls(5);
  REQUIRE(five.size() == 6);
  const double s = (half_t + r - 1e-4) / std::sin(M_PI / 5);
  const Vec3 wedge{-0.02, s * std::sin(M_PI / 5), z_axis + s * std::cos(M_PI / 5)};
  const Vec3 want_wedge = closed_form_force(wedge, 5, touched);
  REQUIRE(touched == 2);
  const Vec3 f_wedge = force_on<TestType>(five, wedge);
  check_close(f_wedge, want_wedge, "wedge of two blades");
  // The faces' normals are 180 - 72 degrees apart: |F| = 2 F cos(54 deg).
  CHECK(std::fabs(norm(f_wedge) - 2 * std::sin(M_PI / 5) * hertz(1e-4)) <= 1e-6 * norm(f_wedge));

  // A flat face far from the shaft and the blade's ends: that blade alone.
  const Vec3 flat{0.0, half_t + r - 1e-4, z_axis + 0.030};
  const Vec3 want_flat = closed_form_force(flat, 5, touched);
  REQUIRE(touched == 1);
  const Vec3 f_flat = force_on<TestType>(five, flat);
  check_close(f_flat, want_flat, "flat blade face");
  CHECK(std::fabs(f_flat.y - hertz(1e-4)) <= test::state_tolerance(1e-9) * hertz(1e-4));

  // Before: the default baffle as one signed-distance grid (2 mm) in the wedge.
  static const std::vector<WallInput> grid = {test::tote_world(1, 2 * r, true, 10.0, 0.002).model.walls[1]};
  const Vec3 g = force_on<TestType>(grid, wedge);
  std::printf("wedge of two blades: solids (%.4g, %.4g, %.4g) N, |F| %.4g N; grid (%.4g, %.4g, %.4g) N, |F| %.4g N; "
              "closed form |F| %.4g N; junction: solids |F| %.4g N, closed form %.4g N\n",
              f_wedge.x, f_wedge.y, f_wedge.z, norm(f_wedge), g.x, g.y, g.z, norm(g), norm(want_wedge),
              norm(f_junction), norm(want_junction));
}

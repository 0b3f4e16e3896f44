// An explicit case becomes a Model: materials, interactions, bodies and the
// run constants copied, the time step chosen or checked against the contact
// times, and impossible initial placements refused with their lines.
#include <catch2/catch.hpp>

#include "case_test_support.hpp"
#include "config/case_file.hpp"
#include "config/case_reader.hpp"
#include "config/model_builder.hpp"
#include "core/error.hpp"
#include "laws/restitution.hpp"
#include "laws/time_step.hpp"

using namespace tumble;
using namespace tumble::config;
using namespace tumble::config::testing;
using Catch::Matchers::Contains;

namespace {
const std::string floor_wall =
    "\n[contact.particle_wall]\nfriction = 0.4\nrolling_friction = 0.02\nrestitution = 0.5\n"
    "\n[[wall]]\ntype = \"plane\"\nname = \"floor\"\npoint = [0, 0, -0.01]\nnormal = [0, 0, 1]\nmaterial = \"glass\"\n";
}

TEST_CASE("an explicit case builds the model it describes", "[config][unit]") {
  const CaseConfig c = read_case_text(two_spheres + floor_wall, "two.toml");
  const Model m = build_explicit_model(c);
  REQUIRE(m.particle_materials.size() == 1);
  CHECK(m.particle_materials[0].youngs_modulus == 48e9);
  REQUIRE(m.wall_materials.size() == 1);
  CHECK(m.particle_particle.c_n == laws::damping_from_restitution(0.9));
  CHECK(m.particle_wall.c_n == laws::damping_from_restitution(0.5));
  CHECK(m.particle_wall.mu_s == 0.4);
  REQUIRE(m.particles.size() == 2);
  CHECK(m.particles[1].v.x == -10.0);
  REQUIRE(m.walls.size() == 1);
  CHECK(m.walls[0].name == "floor");
  CHECK(m.walls[0].spec.point.z == -0.01);
  CHECK(m.dt == 1e-7);
  CHECK(m.skin == Approx(0.2 * 0.02));  // 0 -> 0.2 x the largest diameter (radius 0.01)
  CHECK(m.gravity.z == 0.0);
  CHECK(m.accumulation == Accumulation::deterministic);
  CHECK(m.check_every == 50);
  CHECK(m.reorder_every == 10);
  CHECK_FALSE(m.rotation.enabled);
}

TEST_CASE("without a time step the model takes the recommended one of the smallest particle", "[config][unit]") {
  std::string text = replaced(two_spheres, "time_step = 1e-7\n", "");
  text = replaced(text, "radius = 0.01\nmaterial = \"glass\"\nspecies", "radius = 0.005\nmaterial = \"glass\"\nspecies");
  text = replaced(text, "[0.0101, 0, 0]", "[0.0151, 0, 0]");
  const Model m = build_explicit_model(read_case_text(text, "auto.toml"));
  const laws::TimeStepLimits l = laws::time_step_limits(0.005, 2800, 48e9, 0.2, 2.0);
  CHECK(m.dt == l.recommended);
}

TEST_CASE("a stiff wall shortens the automatic step through the particle-wall Hertz time", "[config][unit]") {
  // A wall 1000 times stiffer than the particle: Y* of the wall contact is
  // nearly 2x that of a pair, with R* = R and m* = m (SPEC.md section 1).
  const std::string text = two_spheres +
                           "\n[[material]]\nname = \"hard\"\ndensity = 7800\nyoungs_modulus = 48e12\npoisson_ratio = 0.2\n" +
                           replaced(floor_wall, "material = \"glass\"", "material = \"hard\"");
  const CaseConfig c = read_case_text(text, "wall.toml");
  const laws::TimeStepLimits pair = laws::time_step_limits(0.01, 2800, 48e9, 0.2, 2.0);
  const double mass = 2800 * 4.0 / 3.0 * M_PI * 1e-6;
  const double y_star = 1.0 / ((1 - 0.04) / 48e9 + (1 - 0.04) / 48e12);
  const double wall_hertz = laws::hertz_contact_time(0.01, mass, y_star, 2.0);
  const laws::TimeStepLimits l = case_time_step_limits(c);
  CHECK(l.rayleigh == pair.rayleigh);
  CHECK(l.hertz == Approx(std::min(pair.hertz, wall_hertz)).epsilon(1e-12));
  CHECK(wall_hertz < pair.hertz);
}

TEST_CASE("an unsafe time step is refused naming the key and its line", "[config][unit]") {
  const std::string text = replaced(two_spheres, "time_step = 1e-7", "time_step = 1e-5");
  const CaseConfig c = read_case_text(text, "fast.toml");
  CHECK_THROWS_WITH(build_explicit_model(c), Contains("fast.toml" + line_tag(text, "time_step") +
                                                      " [simulation] time_step = 1e-05: time step 1e-05 s is unsafe"));
  const CaseConfig d = read_case_text(two_spheres, "two.toml", {"simulation.time_step=1e-5"});
  CHECK_THROWS_WITH(build_explicit_model(d), Contains("--set simulation.time_step=1e-5: [simulation] time_step"));
}

TEST_CASE("a particle whose centre is behind a wall is refused naming both", "[config][unit]") {
  const std::string text = two_spheres + replaced(floor_wall, "[0, 0, -0.01]", "[0, 0, 0.001]");
  const CaseConfig c = read_case_text(text, "behind.toml");
  CHECK_THROWS_WITH(build_explicit_model(c),
                    Contains("behind.toml" + line_tag(text, "[[particle]]") + " [[particle]] #0: the centre is 0.001 m behind") &&
                        Contains("behind.toml" + line_tag(text, "[[wall]]") + " [[wall]] #0 'floor'"));
}

TEST_CASE("particles overlapping by more than 1 % of the smaller radius are refused naming both", "[config][unit]") {
  // Centres 19.7 mm apart, radii 10 mm: overlap 0.3 mm = 3 % of the radius.
  const std::string text = replaced(replaced(two_spheres, "[-0.0101, 0, 0]", "[-0.00985, 0, 0]"), "[0.0101, 0, 0]",
                                    "[0.00985, 0, 0]");
  const CaseConfig c = read_case_text(text, "overlap.toml");
  CHECK_THROWS_WITH(build_explicit_model(c),
                    Contains("overlap.toml" + line_tag(text, "[[particle]]") + " [[particle]] #0 and overlap.toml" +
                             line_tag(text, "[[particle]]\nposition = [0.00985") + " [[particle]] #1 overlap by"));
  // 0.5 % is a touching start, allowed.
  const std::string ok = replaced(replaced(two_spheres, "[-0.0101, 0, 0]", "[-0.009975, 0, 0]"), "[0.0101, 0, 0]",
                                  "[0.009975, 0, 0]");
  CHECK_NOTHROW(build_explicit_model(read_case_text(ok, "touch.toml")));
}

TEST_CASE("a blender case is not built as an explicit model", "[config][unit]") {
  CHECK_THROWS_AS(build_explicit_model(read_case_text(small_blender, "b.toml")), InputError);
}

TEST_CASE("a low restitution refines the automatic step, and a given step too coarse for it is warned about",
          "[config][unit]") {
  const std::string low = replaced(two_spheres, "restitution = 0.9", "restitution = 0.2");
  const std::string text = replaced(low, "time_step = 1e-7\n", "");
  const CaseConfig c = read_case_text(text, "low.toml");
  const laws::TimeStepLimits l = case_time_step_limits(c);
  CHECK(l.restitution < l.hertz / 200);  // e = 0.2 needs about 270 steps per contact for 0.5 %
  CHECK(build_explicit_model(c).dt == l.recommended);
  CHECK(l.recommended == l.restitution);
  CHECK(case_time_step_warning(c).empty());  // "auto": nothing to warn about
  // The old rule's step (a 30th of the contact time) is warned about, naming the key.
  const std::string coarse = format_number(l.hertz / 30);
  const std::string given = replaced(low, "time_step = 1e-7", "time_step = " + coarse);
  const CaseConfig g = read_case_text(given, "given.toml");
  const std::string w = case_time_step_warning(g);
  CHECK_THAT(w, Contains("given.toml" + line_tag(given, "time_step") + " [simulation] time_step"));
  CHECK_THAT(w, Contains("restitution 0.2"));
  CHECK_THAT(w, Contains("keeps it within 0.5 %"));
  // e = 0.9 at the case's own step: no warning.
  CHECK(case_time_step_warning(read_case_text(two_spheres, "two.toml")).empty());
}

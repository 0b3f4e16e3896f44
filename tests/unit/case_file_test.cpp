// Valid case files read to the values they state, with the documented
// defaults for what they leave out, and their canonical text reads back to
// the same case.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <optional>
#include <string>

#include "case_test_support.hpp"
#include "config/case_file.hpp"
#include "core/error.hpp"
#include "laws/restitution.hpp"

using namespace tumble;
using namespace tumble::config;
using namespace tumble::config::testing;

TEST_CASE("an explicit case reads to the values it states and the documented defaults", "[config][unit]") {
  const CaseConfig c = read_case_text(two_spheres, "two.toml");
  CHECK(c.path == "two.toml");
  CHECK_FALSE(c.is_blender());
  REQUIRE(c.time_step);
  CHECK(*c.time_step == 1e-7);
  CHECK(c.duration == 1e-3);
  CHECK(c.gravity.z == 0.0);
  CHECK(c.accumulation == Accumulation::deterministic);
  CHECK(c.check_every == 50);
  CHECK(c.characteristic_speed == 2.0);
  CHECK(c.skin == 0.0);
  CHECK(c.reorder_every == 10);

  REQUIRE(c.materials.size() == 1);
  CHECK(c.materials[0].name == "glass");
  CHECK(c.materials[0].m.density == 2800.0);  // an integer where a float is expected
  CHECK(c.materials[0].m.youngs_modulus == 48e9);
  CHECK(c.materials[0].m.poisson_ratio == 0.2);

  const double c_n = laws::damping_from_restitution(0.9);
  CHECK(c.particle_particle.friction == 0.3);
  CHECK(c.particle_particle.rolling_friction == 0.01);
  CHECK(c.particle_particle.restitution == 0.9);
  CHECK_FALSE(c.particle_particle.damping);
  CHECK(c.particle_particle.resolved.mu_s == 0.3);
  CHECK(c.particle_particle.resolved.mu_r == 0.01);
  CHECK(c.particle_particle.resolved.c_n == c_n);
  CHECK(c.particle_particle.resolved.c_t == c_n);  // c_t = c_n unless given (SPEC.md section 3)
  // No walls: the particle-wall table is optional and copies particle-particle.
  CHECK(c.particle_wall.resolved.c_n == c_n);

  REQUIRE(c.particles.size() == 2);
  CHECK(c.particles[0].x.x == -0.0101);
  CHECK(c.particles[0].v.x == 10.0);
  CHECK(c.particles[0].w.z == 0.0);
  CHECK(c.particles[0].radius == 0.01);
  CHECK(c.particles[0].material == 0);
  CHECK(c.particles[0].species == 0);
  CHECK(c.particles[1].species == 1);
  CHECK(c.walls.empty());

  CHECK(c.trajectory_ids == std::vector<long long>{0, 1});
  CHECK(c.trajectory_interval == 0.0);
  CHECK(c.write_final_state);
  CHECK_THAT(c.sources("particle.1"), Catch::Matchers::Contains("two.toml" + line_tag(two_spheres, "[[particle]]\nposition = [0.0101") + " [[particle]] #1"));
}

TEST_CASE("damping given directly and a separate tangential damping are taken as they are", "[config][unit]") {
  const std::string text = replaced(two_spheres, "restitution = 0.9", "damping = 0.25\ntangential_damping = 0.1");
  const CaseConfig c = read_case_text(text, "d.toml");
  CHECK_FALSE(c.particle_particle.restitution);
  CHECK(c.particle_particle.resolved.c_n == 0.25);
  CHECK(c.particle_particle.resolved.c_t == 0.1);
}

TEST_CASE("time_step = \"auto\" leaves the step to the model builder", "[config][unit]") {
  const CaseConfig c = read_case_text(replaced(two_spheres, "time_step = 1e-7", "time_step = \"auto\""), "a.toml");
  CHECK_FALSE(c.time_step);
  const CaseConfig d = read_case_text(replaced(two_spheres, "time_step = 1e-7\n", ""), "b.toml");
  CHECK_FALSE(d.time_step);
}

TEST_CASE("a plane wall is read with its normal normalised and its material resolved", "[config][unit]") {
  const std::string text = two_spheres +
                           "\n[[material]]\nname = \"steel\"\ndensity = 7800\nyoungs_modulus = 2e11\npoisson_ratio = 0.3\n"
                           "\n[contact.particle_wall]\nfriction = 0.5\nrolling_friction = 0.02\ndamping = 0.3\n"
                           "\n[[wall]]\ntype = \"plane\"\nname = \"floor\"\npoint = [0, 0, -0.5]\nnormal = [0, 0, 2]\nmaterial = \"steel\"\n";
  const CaseConfig c = read_case_text(text, "w.toml");
  REQUIRE(c.walls.size() == 1);
  CHECK(c.walls[0].name == "floor");
  CHECK(c.walls[0].spec.kind == WallKind::plane);
  CHECK(c.walls[0].spec.point.z == -0.5);
  CHECK(c.walls[0].spec.normal.z == 1.0);
  CHECK(c.walls[0].spec.material == 1);
  CHECK(c.particle_wall.resolved.mu_s == 0.5);
  CHECK(c.particle_wall.resolved.c_n == 0.3);
}

TEST_CASE("the canonical text of a case reads back to the same case", "[config][unit]") {
  const CaseConfig c = read_case_text(two_spheres, "two.toml", {"particle.1.radius=0.005"});
  const CaseConfig d = read_case_text(c.text, "copy.toml");
  CHECK(d.text == c.text);
  REQUIRE(d.particles.size() == 2);
  CHECK(d.particles[1].radius == 0.005);
  CHECK(d.particle_particle.resolved.c_n == c.particle_particle.resolved.c_n);
  CHECK(*d.time_step == *c.time_step);
}

TEST_CASE("a blender case gets the assumed vessel, the study's baffle and the documented defaults", "[config][unit]") {
  const CaseConfig c = read_case_text(small_blender, "b.toml");
  REQUIRE(c.is_blender());
  const BlenderConfig& b = *c.blender;
  const geometry::ToteParams tote;
  REQUIRE(b.tote());
  CHECK(b.tote()->bin_width == tote.bin_width);
  CHECK(b.tote()->bin_height == tote.bin_height);
  CHECK(b.tote()->hopper_height == tote.hopper_height);
  CHECK(b.tote()->outlet_width == tote.outlet_width);
  CHECK(b.axis_offset_deg == 30.0);
  CHECK_FALSE(b.axis_height);
  CHECK(b.rpm == 10.0);
  CHECK(b.ramp_time == 0.5);
  CHECK(b.revolutions == 5.0);
  CHECK(b.wall_material == "glass");
  CHECK(b.baffle_enabled);
  const geometry::BaffleParams baffle = geometry::default_baffle_for(tote);
  CHECK(b.baffle.n_blades == 5);
  CHECK(b.baffle.blade_length == baffle.blade_length);
  CHECK(b.baffle.shaft_centre.z() == baffle.shaft_centre.z());
  CHECK(b.grid_spacing == 0.0);
  CHECK(b.grid_cache == default_grid_cache_dir());
  REQUIRE(b.count);
  CHECK(*b.count == 1000);
  CHECK_FALSE(b.fill_fraction);
  CHECK(b.diameter == 0.004);
  CHECK(b.polydispersity == 0.0);
  CHECK(b.particle_material == "glass");
  CHECK(b.loading == "axial");
  CHECK(b.seed == 1u);
  CHECK(b.settle_time == 1.0);
  CHECK(b.settle_energy == 1e-7);
  CHECK(b.analysis_interval == 0.125);
  CHECK(b.cell_size == 0.0);
  CHECK(b.min_particles == 10);
  CHECK(b.pictures_at == std::vector<double>{0.0, 2.5, 5.0});
  CHECK(b.snapshot_interval == 0.5);
  CHECK(b.checkpoint_interval == 1.0);
  CHECK(c.particles.empty());
  CHECK(c.duration == 0.0);
}

TEST_CASE("a blender case reads its vessel, baffle, fill and analysis keys", "[config][unit]") {
  const std::string text = replaced(replaced(small_blender, "[fill]\n",
                                             "\n[baffle]\nblades = 4\nblade_length = 0.24\nphase_deg = 10\n"
                                             "\n[grid]\nspacing = 0.001\ncache_dir = \"/tmp/c\"\n"
                                             "\n[analysis]\ninterval = 0.25\npictures_at = [0, 8]\n\n[fill]\n"),
                                    "count = 1000", "fill_fraction = 0.5\nloading = \"top-bottom\"\npolydispersity = 0.1\nseed = 7");
  const CaseConfig c = read_case_text(text, "b.toml", {"blender.bin_width=0.3", "blender.axis_offset_deg=0",
                                                      "blender.rpm=14", "blender.revolutions=8"});
  const BlenderConfig& b = *c.blender;
  REQUIRE(b.tote());
  CHECK(b.tote()->bin_width == 0.3);
  CHECK(b.axis_offset_deg == 0.0);
  CHECK(b.rpm == 14.0);
  CHECK(b.baffle.n_blades == 4);
  CHECK(b.baffle.blade_length == 0.24);
  CHECK(b.baffle.phase_deg == 10.0);
  CHECK(b.baffle.shaft_length == 0.3);  // spans the wider bin (default_baffle_for)
  CHECK(b.grid_spacing == 0.001);
  CHECK(b.grid_cache == "/tmp/c");
  CHECK_FALSE(b.count);
  CHECK(*b.fill_fraction == 0.5);
  CHECK(b.loading == "top-bottom");
  CHECK(b.polydispersity == 0.1);
  CHECK(b.seed == 7u);
  CHECK(b.analysis_interval == 0.25);
  CHECK(b.pictures_at == std::vector<double>{0.0, 8.0});
}

TEST_CASE("a disabled baffle is not fitted into the vessel", "[config][unit]") {
  const std::string text = replaced(small_blender, "[fill]", "[baffle]\nenabled = false\nblade_length = 0.4\n\n[fill]");
  const CaseConfig c = read_case_text(text, "b.toml");
  CHECK_FALSE(c.blender->baffle_enabled);
}

TEST_CASE("[contact] law chooses the tangential law of every contact class and material pair", "[config][unit]") {
  // Default: the study's law.
  const CaseConfig study = read_case_text(two_spheres, "s.toml");
  CHECK(study.contact_law == "zhou2002");
  CHECK(study.particle_particle.resolved.law == laws::ContactLaw::zhou2002);
  // Chosen: carried into both classes and into [[contact.pair]] values
  // merged from them.
  const std::string text = replaced(two_spheres, "[contact.particle_particle]",
                                    "[contact]\nlaw = \"hertz_mindlin_no_slip\"\n\n[contact.particle_particle]") +
                           "\n[[contact.pair]]\nbetween = [\"glass\", \"glass\"]\nfriction = 0.5\n";
  const CaseConfig c = read_case_text(text, "n.toml");
  CHECK(c.contact_law == "hertz_mindlin_no_slip");
  CHECK(c.particle_particle.resolved.law == laws::ContactLaw::hertz_mindlin_no_slip);
  CHECK(c.particle_wall.resolved.law == laws::ContactLaw::hertz_mindlin_no_slip);
  REQUIRE(c.pair_contacts.size() == 1);
  CHECK(c.pair_contacts[0].resolved.particle_particle.law == laws::ContactLaw::hertz_mindlin_no_slip);
  CHECK(c.pair_contacts[0].resolved.particle_particle.mu_s == 0.5);
  // The canonical text keeps the choice.
  CHECK(read_case_text(c.text, "again.toml").particle_particle.resolved.law ==
        laws::ContactLaw::hertz_mindlin_no_slip);
  // An unknown law names its line and the choices.
  const std::string bad = replaced(text, "hertz_mindlin_no_slip", "hertz_mindlin");
  try {
    read_case_text(bad, "bad.toml");
    FAIL("an unknown law was accepted");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("bad.toml" + line_tag(bad, "law = ")));
    CHECK_THAT(e.what(), Catch::Matchers::Contains("zhou2002"));
    CHECK_THAT(e.what(), Catch::Matchers::Contains("hertz_mindlin_no_slip"));
  }
}

TEST_CASE("the grid cache defaults to the user cache folder: TUMBLE_CACHE_DIR, XDG_CACHE_HOME, HOME", "[config][unit]") {
  // Saved and restored: other tests read the same environment.
  const auto saved = [](const char* name) -> std::optional<std::string> {
    const char* v = std::getenv(name);
    return v ? std::optional<std::string>(v) : std::nullopt;
  };
  const auto own = saved("TUMBLE_CACHE_DIR"), xdg = saved("XDG_CACHE_HOME"), home = saved("HOME");
  const auto restore = [](const char* name, const std::optional<std::string>& v) {
    if (v) setenv(name, v->c_str(), 1);
    else unsetenv(name);
  };
  setenv("HOME", "/home/someone", 1);
  unsetenv("TUMBLE_CACHE_DIR");
  unsetenv("XDG_CACHE_HOME");
  CHECK(default_grid_cache_dir() == "/home/someone/.cache/tumble");
  setenv("XDG_CACHE_HOME", "", 1);  // empty counts as unset (XDG base-directory specification)
  CHECK(default_grid_cache_dir() == "/home/someone/.cache/tumble");
  setenv("XDG_CACHE_HOME", "/var/cache/me", 1);
  CHECK(default_grid_cache_dir() == "/var/cache/me/tumble");
  setenv("TUMBLE_CACHE_DIR", "/scratch/grids", 1);
  CHECK(default_grid_cache_dir() == "/scratch/grids");
  unsetenv("TUMBLE_CACHE_DIR");
  unsetenv("XDG_CACHE_HOME");
  unsetenv("HOME");
  CHECK(default_grid_cache_dir() == ".tumble-cache");
  restore("TUMBLE_CACHE_DIR", own);
  restore("XDG_CACHE_HOME", xdg);
  restore("HOME", home);
}

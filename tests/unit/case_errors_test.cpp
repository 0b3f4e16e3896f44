// Every user error in a case file is an InputError naming the file, the line
// and the key, and the allowed range (SPEC.md section 7). Line numbers are
// found from the text, never hard-coded.
#include "tumble/source_paths.hpp"
#include <catch2/catch.hpp>

#include "case_test_support.hpp"
#include "config/case_file.hpp"
#include "config/model_builder.hpp"
#include "core/error.hpp"
#include "laws/restitution.hpp"

using namespace tumble;
using namespace tumble::config;
using namespace tumble::config::testing;
using Catch::Matchers::Contains;

namespace {

// The message read_case_text gives for `text`, or "" if it reads fine.
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    read_case_text(text, "bad.toml", overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// bad.toml:<line of snippet>: in the message.
std::string at(const std::string& text, const std::string& snippet) { return "bad.toml" + line_tag(text, snippet); }

}  // namespace

TEST_CASE("an unknown key names its line, its table and the nearest known key", "[config][unit]") {
  const std::string text = replaced(two_spheres, "friction = 0.3", "frction = 0.3");
  const std::string msg = error_of(text);
  CHECK_THAT(msg, Contains(at(text, "frction") + " unknown key 'frction' in [contact.particle_particle] "
                                                 "(did you mean 'friction'?)"));
}

TEST_CASE("an unknown key that is no typo is listed with the known keys", "[config][unit]") {
  const std::string text = replaced(two_spheres, "duration = 1e-3", "duration = 1e-3\ncolour = \"red\"");
  CHECK_THAT(error_of(text), Contains(at(text, "colour") + " unknown key 'colour' in [simulation] (known here: "));
  CHECK_THAT(error_of(text), Contains("time_step"));
}

TEST_CASE("an unknown table is refused with its line", "[config][unit]") {
  const std::string text = two_spheres + "\n[simulaton.extra]\nx = 1\n";
  CHECK_THAT(error_of(text), Contains(at(text, "[simulaton.extra]") + " unknown table [simulaton] (did you mean 'simulation'?)"));
  const std::string t2 = two_spheres + "\n[[particles]]\nradius = 1\n";
  CHECK_THAT(error_of(t2), Contains(at(t2, "[[particles]]") + " unknown table [[particles]] (did you mean 'particle'?)"));
  const std::string t3 = replaced(two_spheres, "[output]", "[output.extra]");
  CHECK_THAT(error_of(t3), Contains(at(t3, "[output.extra]") + " unknown table [output.extra]"));
}

TEST_CASE("a value of the wrong type names the entry, the key and both types", "[config][unit]") {
  const std::string text = replaced(two_spheres, "radius = 0.01\nmaterial = \"glass\"\nspecies = 1",
                                    "radius = \"big\"\nmaterial = \"glass\"\nspecies = 1");
  CHECK_THAT(error_of(text), Contains(at(text, "\"big\"") + " [[particle]] #1 radius: expected a number, got a string"));
  const std::string t2 = replaced(two_spheres, "velocity = [10, 0, 0]", "velocity = [10, 0]");
  CHECK_THAT(error_of(t2), Contains(at(t2, "[10, 0]") + " [[particle]] #0 velocity = [10, 0]: expected 3 numbers"));
  const std::string t3 = replaced(two_spheres, "species = 1", "species = 1.0");
  CHECK_THAT(error_of(t3), Contains(at(t3, "species = 1.0") + " [[particle]] #1 species: expected an integer, got a float"));
}

TEST_CASE("a negative radius is refused with the allowed range", "[config][unit]") {
  const std::string text = replaced(two_spheres, "radius = 0.01", "radius = -0.01");
  CHECK_THAT(error_of(text), Contains(at(text, "-0.01\n") + " [[particle]] #0 radius = -0.01: must be > 0"));
}

TEST_CASE("a negative friction coefficient is refused with the allowed range", "[config][unit]") {
  const std::string text = replaced(two_spheres, "friction = 0.3", "friction = -0.3");
  CHECK_THAT(error_of(text), Contains(at(text, "friction = -0.3") +
                                      " [contact.particle_particle] friction = -0.3: must be >= 0"));
}

TEST_CASE("a restitution outside [0.01, 1] is refused", "[config][unit]") {
  const std::string text = replaced(two_spheres, "restitution = 0.9", "restitution = 1.2");
  CHECK_THAT(error_of(text), Contains(at(text, "1.2") +
                                      " [contact.particle_particle] restitution = 1.2: must be in [0.01, 1]"));
}

TEST_CASE("restitution and damping together are refused, and one of them is required", "[config][unit]") {
  const std::string text = replaced(two_spheres, "restitution = 0.9", "restitution = 0.9\ndamping = 0.2");
  CHECK_THAT(error_of(text), Contains(at(text, "damping") +
                                      " [contact.particle_particle] damping = 0.2: give either restitution or damping"));
  const std::string t2 = replaced(two_spheres, "restitution = 0.9", "");
  CHECK_THAT(error_of(t2), Contains(at(t2, "[contact.particle_particle]") +
                                    " [contact.particle_particle]: missing key 'restitution'"));
}

TEST_CASE("a poisson ratio of 0.5 or more is refused", "[config][unit]") {
  const std::string text = replaced(two_spheres, "poisson_ratio = 0.2", "poisson_ratio = 0.5");
  CHECK_THAT(error_of(text), Contains(at(text, "poisson_ratio") + " [[material]] #0 poisson_ratio = 0.5: must be in [0, 0.5)"));
}

TEST_CASE("an unknown material name lists the known ones", "[config][unit]") {
  const std::string text = replaced(two_spheres, "material = \"glass\"\nspecies", "material = \"glas\"\nspecies");
  CHECK_THAT(error_of(text), Contains(at(text, "\"glas\"") + " [[particle]] #1 material = \"glas\": no [[material]] is "
                                                             "named 'glas' (did you mean 'glass'?); known: 'glass'"));
}

TEST_CASE("a missing required key names the table and its line", "[config][unit]") {
  const std::string text = replaced(two_spheres, "radius = 0.01\nmaterial = \"glass\"\nspecies", "material = \"glass\"\nspecies");
  CHECK_THAT(error_of(text), Contains(at(text, "[[particle]]\nposition = [0.0101") +
                                      " [[particle]] #1: missing key 'radius' (a number that must be > 0)"));
}

TEST_CASE("cases without materials or without particles are refused", "[config][unit]") {
  const std::string no_particles = two_spheres.substr(0, two_spheres.find("[[particle]]"));
  CHECK_THAT(error_of(no_particles), Contains("bad.toml: the case has neither [[particle]] entries nor a [blender]"));
  const std::string t2 = replaced(two_spheres, "[[material]]", "[[materials]]");
  CHECK_THAT(error_of(t2), Contains(at(t2, "[[materials]]") + " unknown table [[materials]] (did you mean 'material'?)"));
}

TEST_CASE("a plane wall needs a material and a non-zero normal", "[config][unit]") {
  const std::string wall = "\n[contact.particle_wall]\nfriction = 0.5\nrolling_friction = 0\nrestitution = 0.5\n"
                           "\n[[wall]]\ntype = \"plane\"\npoint = [0, 0, -1]\nnormal = [0, 0, 0]\nmaterial = \"glass\"\n";
  const std::string text = two_spheres + wall;
  CHECK_THAT(error_of(text), Contains(at(text, "normal = [0, 0, 0]") + " [[wall]] #0 normal = [0, 0, 0]: must not be the zero vector"));
  const std::string good = replaced(text, "normal = [0, 0, 0]", "normal = [0, 0, 1]");
  const std::string t2 = two_spheres + replaced(good.substr(two_spheres.size()), "material = \"glass\"\n", "");
  CHECK_THAT(error_of(t2), Contains(at(t2, "[[wall]]") + " [[wall]] #0: missing key 'material'"));
  const std::string t3 = replaced(good, "[contact.particle_wall]", "[contact.not_walls]");
  CHECK_THAT(error_of(t3), Contains(at(t3, "[contact.particle_particle]") + " missing table [contact.particle_wall]") &&
                               Contains("the case has [[wall]] entries"));
}

TEST_CASE("a missing file and a TOML syntax error are reported with file, line and column", "[config][unit]") {
  CHECK_THROWS_WITH(read_case(std::string(TUMBLE_TEST_TMP) + "/config/none.toml"), Contains("none.toml: missing file"));
  const std::string path = write_case("syntax.toml", replaced(two_spheres, "[contact.particle_particle]", "[contact.particle_particle"));
  CHECK_THROWS_WITH(read_case(path), Contains(path + line_tag(replaced(two_spheres, "[contact.particle_particle]", "[contact.particle_particle"), "[contact.particle_particle")) &&
                                         Contains("TOML syntax error"));
  const std::string dup = replaced(two_spheres, "duration = 1e-3", "duration = 1e-3\nduration = 2e-3");
  CHECK_THAT(error_of(dup), Contains(at(dup, "duration = 2e-3")) && Contains("TOML syntax error"));
}

TEST_CASE("keys of the other kind of case are refused with the reason", "[config][unit]") {
  const std::string t1 = two_spheres + "\n[fill]\ncount = 3\n";
  CHECK_THAT(error_of(t1), Contains(at(t1, "[fill]") + " [fill] belongs to a blender case"));
  const std::string t2 = small_blender + "\n[[particle]]\nradius = 1\n";
  CHECK_THAT(error_of(t2), Contains(at(t2, "[[particle]]") + " [[particle]] belongs to an explicit case"));
  const std::string t3 = small_blender + "\n[simulation]\nduration = 2\n";
  CHECK_THAT(error_of(t3), Contains(at(t3, "duration = 2") + " [simulation] duration = 2: a blender case runs for"));
  const std::string t4 = two_spheres + "snapshot_interval = 1\n";
  CHECK_THAT(error_of(t4), Contains(at(t4, "snapshot_interval") + " [output] snapshot_interval = 1: counts revolutions"));
  // A blender run writes no trajectory or contact tables: said, not ignored
  // in silence (a warning: older blender cases set write_final_state).
  for (const std::string key : {"contacts", "trajectory_ids", "write_final_state"}) {
    const std::string t5 = small_blender + "\n[output]\n" + key + (key == "trajectory_ids" ? " = [3]\n" : " = true\n");
    const CaseConfig c = read_case_text(t5, "bad.toml");
    REQUIRE(c.warnings.size() == 1);
    CHECK_THAT(c.warnings[0], Contains(at(t5, key) + " [output] " + key + ": ignored: it belongs to an explicit case"));
  }
  CHECK(read_case_text(small_blender, "bad.toml").warnings.empty());
}

TEST_CASE("blender case errors name the table, the key and the line", "[config][unit]") {
  const std::string t1 = replaced(small_blender, "[fill]", "[baffle]\nblade_length = 0.3\n\n[fill]");
  CHECK_THAT(error_of(t1), Contains(at(t1, "[baffle]") + " [baffle]: baffle.blade_length (0.3") &&
                               Contains("longer than the bin"));
  const std::string t2 = replaced(small_blender, "count = 1000", "count = 1000\nfill_fraction = 0.5");
  CHECK_THAT(error_of(t2), Contains(at(t2, "fill_fraction") + " [fill] fill_fraction = 0.5: give either count or fill_fraction"));
  const std::string t3 = replaced(small_blender, "count = 1000\n", "");
  CHECK_THAT(error_of(t3), Contains(at(t3, "[fill]") + " [fill]: missing key 'count'"));
  const std::string t4 = replaced(small_blender, "[blender]\n", "[blender]\noutlet_width = 0.3\n");
  CHECK_THAT(error_of(t4), Contains(at(t4, "outlet_width") + " [blender] outlet_width = 0.3: must be <= bin_width"));
  const std::string t5 = replaced(small_blender, "count = 1000", "count = 1000\nloading = \"left-right\"");
  CHECK_THAT(error_of(t5), Contains(at(t5, "left-right") + " [fill] loading = \"left-right\": must be one of \"axial\", "
                                                           "\"top-bottom\", \"front-back\", \"random\""));
  // (Revolutions past the end are allowed and skipped with a note; a
  // negative one is refused.)
  const std::string t6 = replaced(small_blender, "[fill]", "[analysis]\npictures_at = [0, -1]\n\n[fill]");
  CHECK_THAT(error_of(t6), Contains(at(t6, "pictures_at") + " [analysis] pictures_at = [0, -1]: entry 1 (-1) must be"));
  const std::string t7 = replaced(small_blender, "[contact.particle_wall]", "[contact.particle_walls]");
  CHECK_THAT(error_of(t7), Contains(at(t7, "[contact.particle_walls]") + " unknown table [contact.particle_walls] "
                                                                         "(did you mean 'particle_wall'?)"));
}

TEST_CASE("a rigid wall material has no constants; particles may not be rigid", "[config][unit]") {
  const std::string steel = "[[material]]\nname = \"steel\"\nrigid = true\n";
  // Accepted for the blender's walls, with no density, modulus or ratio.
  const std::string ok = replaced(small_blender, "[blender]\nwall_material = \"glass\"",
                                  "[blender]\nwall_material = \"steel\"") + steel;
  const CaseConfig c = read_case_text(ok, "ok.toml", {});
  REQUIRE(c.materials.size() == 2);
  CHECK(c.materials[1].m.rigid);
  CHECK_FALSE(c.materials[0].m.rigid);
  // A constant given to a rigid material is refused by its key and line.
  const std::string with_density = ok + "density = 7800\n";
  CHECK_THAT(error_of(with_density), Contains(at(with_density, "density = 7800") + " [[material]] #1 density = 7800: a rigid material"));
  // The beads cannot be rigid.
  const std::string rigid_beads = replaced(ok, "particle_material = \"glass\"", "particle_material = \"steel\"");
  CHECK_THAT(error_of(rigid_beads), Contains(at(rigid_beads, "particle_material = \"steel\"")));
  CHECK_THAT(error_of(rigid_beads), Contains("is rigid (rigid = true)"));
  const std::string rigid_sphere = two_spheres + steel;
  const std::string t = replaced(rigid_sphere, "radius = 0.01\nmaterial = \"glass\"\nspecies = 1",
                                 "radius = 0.01\nmaterial = \"steel\"\nspecies = 1");
  CHECK_THAT(error_of(t), Contains("[[particle]] #1 material = \"steel\": material 'steel' is rigid"));
  // rigid must be a boolean.
  const std::string not_bool = replaced(ok, "rigid = true", "rigid = \"yes\"");
  CHECK_THAT(error_of(not_bool), Contains(at(not_bool, "rigid = \"yes\"")));
}

TEST_CASE("[[contact.pair]] overrides the class values for one pair of materials", "[config][unit]") {
  const std::string steel =
      "[[material]]\nname = \"steel\"\ndensity = 7800\nyoungs_modulus = 2.16e6\npoisson_ratio = 0.3\n";
  const std::string pair = "[[contact.pair]]\nbetween = [\"steel\", \"glass\"]\nfriction = 0.1\nrestitution = 0.5\n";
  const std::string ok = small_blender + steel + pair;
  const CaseConfig c = read_case_text(ok, "ok.toml", {});
  REQUIRE(c.pair_contacts.size() == 1);
  CHECK(c.pair_contacts[0].a == 1);
  CHECK(c.pair_contacts[0].b == 0);
  const auto merged = material_pair_contacts(c);
  REQUIRE(merged.size() == 1);
  CHECK(merged[0].particle_wall.mu_s == 0.1);
  CHECK(merged[0].particle_particle.mu_s == 0.1);
  CHECK(merged[0].particle_wall.mu_r == c.particle_wall.resolved.mu_r);  // not given: the class value
  CHECK(merged[0].particle_wall.c_n == Approx(laws::damping_from_restitution(0.5)));
  CHECK(merged[0].particle_wall.c_t == merged[0].particle_wall.c_n);
  // Errors name the entry, key and line.
  const std::string unknown = replaced(ok, "[\"steel\", \"glass\"]", "[\"steel\", \"glas\"]");
  CHECK_THAT(error_of(unknown), Contains(at(unknown, "between") + " [[contact.pair]] #0 between"));
  CHECK_THAT(error_of(unknown), Contains("no [[material]] is named 'glas' (did you mean 'glass'?)"));
  const std::string one = replaced(ok, "[\"steel\", \"glass\"]", "[\"steel\"]");
  CHECK_THAT(error_of(one), Contains("expected the names of two materials"));
  const std::string twice = ok + replaced(pair, "[\"steel\", \"glass\"]", "[\"glass\", \"steel\"]");
  CHECK_THAT(error_of(twice), Contains("[[contact.pair]] #1 between"));
  CHECK_THAT(error_of(twice), Contains("this pair of materials is already given at " + at(twice, "between") +
                                       " [[contact.pair]] #0 between"));
  const std::string empty = small_blender + steel + "[[contact.pair]]\nbetween = [\"steel\", \"glass\"]\n";
  CHECK_THAT(error_of(empty), Contains("gives no value"));
  const std::string both = ok + "damping = 0.3\n";
  CHECK_THAT(error_of(both), Contains("give either restitution or damping"));
  const std::string missing = small_blender + steel + "[[contact.pair]]\nfriction = 0.2\n";
  CHECK_THAT(error_of(missing), Contains("missing key 'between'"));
}

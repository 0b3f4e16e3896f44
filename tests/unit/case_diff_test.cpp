// The case comparison behind --resume (config/case_diff): a resumed run must
// refuse every change of physics and name it, and accept a moved grid cache.
// The texts are in the resolved form CaseConfig::text holds: a header per
// table, one "key = value" per line.
#include <catch2/catch.hpp>

#include "config/case_diff.hpp"

using tumble::config::case_differences;
using tumble::config::physics_entries;

TEST_CASE("the same case has no differences", "[unit]") {
  const std::string text = "[fill]\ncount = 100\nloading = \"axial\"\n\n[blender]\nrpm = 10.0\n";
  CHECK(case_differences(text, text).empty());
}

TEST_CASE("a changed value is named with its table, the new value and the old one", "[unit]") {
  CHECK(case_differences("[fill]\ncount = 100\n", "[fill]\ncount = 200\n") == "[fill] count = 200 (was 100)");
}

TEST_CASE("a key added or removed is named, and several differences are all listed", "[unit]") {
  const std::string saved = "[blender]\nrpm = 10.0\nrevolutions = 5.0\n";
  const std::string now = "[blender]\nrpm = 12.0\nramp_time = 0.5\n";
  CHECK(case_differences(saved, now) ==
        "[blender] ramp_time = 0.5 (not in the run's case); [blender] rpm = 12.0 (was 10.0); "
        "[blender] revolutions = 5.0 (missing now)");
}

TEST_CASE("the same key in two tables is two entries", "[unit]") {
  CHECK(case_differences("[fill]\nseed = 1\n[analysis]\nseed = 1\n", "[fill]\nseed = 1\n[analysis]\nseed = 2\n") ==
        "[analysis] seed = 2 (was 1)");
}

TEST_CASE("entries of an array of tables are compared by position", "[unit]") {
  const std::string saved = "[[material]]\nname = \"glass\"\n[[material]]\nname = \"steel\"\n";
  const std::string now = "[[material]]\nname = \"steel\"\n[[material]]\nname = \"glass\"\n";
  const auto entries = physics_entries(saved);
  REQUIRE(entries.size() == 2);
  CHECK(entries.at("[[material]] #0 name") == "name = \"glass\"");
  CHECK(entries.at("[[material]] #1 name") == "name = \"steel\"");
  CHECK(case_differences(saved, now) ==
        "[[material]] name = \"steel\" (was \"glass\"); [[material]] name = \"glass\" (was \"steel\")");
}

TEST_CASE("the grid cache directory may differ: it does not change the physics", "[unit]") {
  CHECK(case_differences("[grid]\ncache_dir = \"a\"\nspacing = 0.001\n", "[grid]\ncache_dir = \"b\"\nspacing = 0.001\n")
            .empty());
  CHECK(case_differences("[grid]\nspacing = 0.001\n", "[grid]\ncache_dir = \"b\"\nspacing = 0.001\n").empty());
}

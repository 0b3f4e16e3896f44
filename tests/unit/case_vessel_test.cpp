// [vessel]: the vessel kinds, their keys, the Gallay tote's keys in
// [blender] kept for old cases, and the refusals (file, line and key).
#include <catch2/catch.hpp>

#include "config/case_diff.hpp"
#include "config/case_file.hpp"
#include "core/error.hpp"
#include "case_test_support.hpp"

using namespace tumble;
using namespace tumble::config;
using namespace tumble::config::testing;

namespace {

std::string with_vessel(const std::string& vessel_table) {
  return replaced(small_blender, "[fill]\n", vessel_table + "\n[fill]\n");
}

}  // namespace

TEST_CASE("a [vessel] table picks the vessel, its keys and its default axis", "[config][unit]") {
  const std::string text = with_vessel("[vessel]\ntype = \"drum\"\nradius = 0.12\nlength = 0.2\nlifters = 4\n");
  const CaseConfig c = read_case_text(text, "d.toml");
  const auto* d = std::get_if<geometry::DrumParams>(&c.blender->vessel);
  REQUIRE(d);
  CHECK(d->radius == 0.12);
  CHECK(d->length == 0.2);
  CHECK(d->lifters == 4);
  CHECK_FALSE(c.blender->tote());
  CHECK_FALSE(c.blender->baffle_enabled);       // no baffle in a drum
  CHECK(c.blender->axis_offset_deg == 0.0);     // the drum's own axis
  CHECK(c.blender->axis_z() == 0.0);

  const CaseConfig v = read_case_text(with_vessel("[vessel]\ntype = \"v_blender\"\nangle_deg = 90\n"), "v.toml");
  REQUIRE(std::holds_alternative<geometry::VBlenderParams>(v.blender->vessel));
  CHECK(v.blender->axis_z() == Approx(0.5 * 0.2 * std::cos(M_PI / 4)));
  for (const char* type : {"bohle_tote", "double_cone", "gallay_tote"})
    CHECK(geometry::vessel_type(read_case_text(with_vessel(std::string("[vessel]\ntype = \"") + type + "\"\n"), "t.toml")
                                    .blender->vessel) == type);
}

TEST_CASE("the Gallay tote's keys are read from [blender] or [vessel], never both", "[config][unit]") {
  const std::string old = replaced(small_blender, "[blender]\n", "[blender]\nbin_width = 0.3\n");
  CHECK(read_case_text(old, "o.toml").blender->tote()->bin_width == 0.3);
  const CaseConfig v = read_case_text(with_vessel("[vessel]\ntype = \"gallay_tote\"\nbin_height = 0.2\n"), "g.toml");
  CHECK(v.blender->tote()->bin_height == 0.2);
  CHECK(v.blender->baffle_enabled);  // the tote keeps its baffle

  const std::string both = replaced(with_vessel("[vessel]\ntype = \"gallay_tote\"\nbin_width = 0.3\n"), "[blender]\n",
                                    "[blender]\nbin_width = 0.3\n");
  CHECK_THROWS_WITH(read_case_text(both, "b.toml"),
                    Catch::Contains("[vessel] bin_width = 0.3: also given in [blender]") && Catch::Contains("b.toml:"));
  const std::string other = replaced(with_vessel("[vessel]\ntype = \"drum\"\n"), "[blender]\n", "[blender]\nbin_width = 0.3\n");
  CHECK_THROWS_WITH(read_case_text(other, "x.toml"),
                    Catch::Contains("x.toml" + line_tag(other, "bin_width")) &&
                        Catch::Contains("is the Gallay tote's, but the vessel is [vessel] type = \"drum\""));
}

TEST_CASE("bad [vessel] input is refused naming file, line and key", "[config][unit]") {
  const auto fails = [](const std::string& table, const std::string& snippet, const std::string& what) {
    const std::string text = with_vessel(table);
    INFO(table);
    CHECK_THROWS_WITH(read_case_text(text, "e.toml"),
                      Catch::Contains("e.toml" + line_tag(text, snippet)) && Catch::Contains(what));
  };
  fails("[vessel]\ntype = \"drum\"\nradius = 0.1\nlenght = 0.2\n", "lenght", "did you mean 'length'");
  fails("[vessel]\ntype = \"drum\"\nbin_width = 0.2\n", "bin_width", "unknown key 'bin_width'");
  fails("[vessel]\ntype = \"cylinder\"\n", "type", "must be one of");
  fails("[vessel]\nradius = 0.1\n", "[vessel]", "missing key 'type'");
  fails("[vessel]\ntype = \"v_blender\"\narm_length = 0.05\n", "arm_length", "arm_length = 0.05: must be >");
  fails("[vessel]\ntype = \"double_cone\"\nend_radius = 0.2\n", "end_radius", "must be < radius");
  fails("[vessel]\ntype = \"bohle_tote\"\noutlet_diameter = 0.3\n", "outlet_diameter", "must be < hopper_diameter");
  fails("[vessel]\ntype = \"drum\"\nlifters = 40\nlifter_width = 0.03\n", "lifter_width", "overlap");
  fails("[vessel]\ntype = \"drum\"\nend_caps = false\n", "end_caps", "an open drum is not supported");
  fails("[vessel]\ntype = \"drum\"\nend_caps = \"open\"\n", "end_caps", "give end_caps = \"fixed\"");
  fails("[vessel]\ntype = \"drum\"\nend_caps = \"glass\"\n", "end_caps", "must be one of \"turning\", \"fixed\"");
  fails("[vessel]\ntype = \"mesh\"\nmesh = \"no_such.stl\"\n", "mesh =", "no such mesh file");
  fails("[vessel]\ntype = \"drum\"\n\n[baffle]\nblades = 3\n", "[baffle]", "designed for the Gallay tote");
  const std::string planes = replaced(with_vessel("[vessel]\ntype = \"drum\"\n"), "[blender]\n", "[blender]\nvessel_walls = \"planes\"\n");
  CHECK_THROWS_WITH(read_case_text(planes, "p.toml"),
                    Catch::Contains("p.toml" + line_tag(planes, "vessel_walls")) && Catch::Contains("only the Gallay tote"));
  const std::string high = replaced(with_vessel("[vessel]\ntype = \"drum\"\n"), "[blender]\n", "[blender]\naxis_height = 0.5\n");
  CHECK_THROWS_WITH(read_case_text(high, "h.toml"), Catch::Contains("axis_height = 0.5: must be in"));
}

TEST_CASE("a drum's end_caps: true or \"turning\" turn with it, \"fixed\" stay still; fixed needs the drum's own axis",
          "[config][unit]") {
  const auto ends = [](const std::string& value) {
    const CaseConfig c = read_case_text(with_vessel("[vessel]\ntype = \"drum\"\nend_caps = " + value + "\n"), "d.toml");
    return std::get<geometry::DrumParams>(c.blender->vessel).ends;
  };
  CHECK(ends("true") == geometry::DrumEnds::turning);
  CHECK(ends("\"turning\"") == geometry::DrumEnds::turning);
  CHECK(ends("\"fixed\"") == geometry::DrumEnds::fixed);
  const std::string fixed = with_vessel("[vessel]\ntype = \"drum\"\nend_caps = \"fixed\"\n");
  const std::string turned = replaced(fixed, "[blender]\n", "[blender]\naxis_offset_deg = 30\n");
  CHECK_THROWS_WITH(read_case_text(turned, "t.toml"), Catch::Contains("t.toml" + line_tag(turned, "axis_offset_deg")) &&
                                                          Catch::Contains("must turn about its own axis"));
  const std::string raised = replaced(fixed, "[blender]\n", "[blender]\naxis_height = 0.01\n");
  CHECK_THROWS_WITH(read_case_text(raised, "r.toml"), Catch::Contains("r.toml" + line_tag(raised, "axis_height")) &&
                                                          Catch::Contains("must turn about its own axis"));
  CHECK_NOTHROW(read_case_text(replaced(fixed, "[blender]\n", "[blender]\naxis_offset_deg = 180\n"), "f.toml"));
}

TEST_CASE("--resume's case diff sees a changed vessel", "[config][unit]") {
  const CaseConfig a = read_case_text(with_vessel("[vessel]\ntype = \"drum\"\nradius = 0.1\n"), "a.toml");
  const CaseConfig b = read_case_text(with_vessel("[vessel]\ntype = \"drum\"\nradius = 0.11\n"), "a.toml");
  const CaseConfig t = read_case_text(with_vessel("[vessel]\ntype = \"double_cone\"\nradius = 0.1\n"), "a.toml");
  CHECK_THAT(case_differences(a.text, b.text), Catch::Contains("[vessel] radius = 0.11 (was 0.1)"));
  CHECK_THAT(case_differences(a.text, t.text), Catch::Contains("[vessel] type = \"double_cone\""));
  CHECK(case_differences(a.text, a.text).empty());
}

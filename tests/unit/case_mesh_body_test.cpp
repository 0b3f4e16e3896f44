// [[body]]: the keys of a blender case's extra bodies from meshes, their
// defaults, and the refusals (file, line and key), with a cube STL the test
// writes itself.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "config/case_diff.hpp"
#include "config/case_file.hpp"
#include "core/error.hpp"
#include "case_test_support.hpp"
#include "../geometry/mesh_fixtures.hpp"

using namespace tumble;
using namespace tumble::config;
using namespace tumble::config::testing;

namespace {

// An ASCII STL of the cube of side `side` (file units) centred at the origin,
// its triangles facing out.
void write_cube_stl(const std::string& path, double side) {
  tumble::geometry::testing::write_ascii_stl(tumble::geometry::testing::cube_mesh(Eigen::Vector3d::Zero(), 0.5 * side),
                                             path);
}

// small_blender without its baffle and with `bodies` after [fill], written
// beside cube.stl (a 40 mm cube in millimetres).
std::string body_case(const std::string& name, const std::string& bodies) {
  const std::filesystem::path dir = std::filesystem::path(TUMBLE_TEST_TMP) / "config";
  std::filesystem::create_directories(dir);
  write_cube_stl((dir / "cube.stl").string(), 40.0);
  const std::string text = replaced(small_blender, "[fill]\n", "[baffle]\nenabled = false\n\n[fill]\n") + "\n" + bodies;
  return write_case(name, text);
}

const std::string kCube = "[[body]]\nmesh = \"cube.stl\"\nscale = 0.001\ntranslation = [0.0, 0.0, 0.08]\n";

}  // namespace

TEST_CASE("[[body]] reads a mesh body, its placement, rotating flag and material", "[config][unit]") {
  const std::string steel = "\n[[material]]\nname = \"steel\"\ndensity = 7800\nyoungs_modulus = 2e8\npoisson_ratio = 0.3\n";
  const CaseConfig c = read_case(body_case("bodies.toml", kCube + "\n[[body]]\nname = \"insert\"\nmesh = \"cube.stl\"\n"
                                                          "scale = 0.001\ntranslation = [0.05, 0.0, 0.0]\n"
                                                          "rotating = false\nmaterial = \"steel\"\n" + steel));
  REQUIRE(c.blender->bodies.size() == 2);
  const MeshBodyConfig& a = c.blender->bodies[0];
  CHECK(a.name == "body 0");
  CHECK(a.rotating);
  CHECK(a.material_index == c.blender->wall_material_index);
  CHECK(std::abs(a.mesh.report.signed_volume) == Approx(0.04 * 0.04 * 0.04).epsilon(1e-9));
  CHECK(a.mesh.report.bounds.lo.z() == Approx(0.06));
  CHECK(a.mesh.content_hash.size() == 16);
  const MeshBodyConfig& b = c.blender->bodies[1];
  CHECK(b.name == "insert");
  CHECK_FALSE(b.rotating);
  CHECK(b.material_index == c.material_index("steel"));
  CHECK(b.mesh.report.bounds.hi.x() == Approx(0.07));
}

TEST_CASE("bad [[body]] input is refused naming file, line and key", "[config][unit]") {
  const auto fails = [](const std::string& bodies, const std::string& snippet, const std::string& what) {
    const std::string path = body_case("bad_body.toml", bodies);
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    INFO(bodies);
    CHECK_THROWS_WITH(read_case(path), Catch::Contains(path + line_tag(text, snippet)) && Catch::Contains(what));
  };
  fails("[[body]]\nmesh = \"no_such.stl\"\n", "mesh = \"no_such", "[[body]] #0 mesh");
  fails("[[body]]\nmesh = \"cube.stl\"\nscale = 0.001\ntranslation = [0.0, 0.0, 0.3]\n", "mesh = \"cube",
        "outside the vessel's box");
  fails("[[body]]\nmesh = \"cube.stl\"\n", "mesh = \"cube", "outside the vessel's box");  // 40 m: the unit forgotten
  fails(kCube + "material = \"gold\"\n", "material = \"gold", "gold");
  fails(kCube + "rotating = 1\n", "rotating = 1", "expected");
  fails(kCube + "name = \"vessel\"\n", "name = \"vessel", "already taken");
  fails(kCube + "scael = 0.001\n", "scael", "did you mean 'scale'");
  fails("[[body]]\nscale = 0.001\n", "[[body]]", "mesh");
}

TEST_CASE("[[body]] belongs to a blender case", "[config][unit]") {
  const std::string text = two_spheres + "\n[[body]]\nmesh = \"cube.stl\"\n";
  CHECK_THROWS_WITH(read_case_text(text, "x.toml"),
                    Catch::Contains("x.toml" + line_tag(text, "[[body]]")) && Catch::Contains("belongs to a blender case"));
}

TEST_CASE("--resume's case diff sees a changed [[body]]", "[config][unit]") {
  const CaseConfig a = read_case(body_case("diff_a.toml", kCube));
  const CaseConfig b = read_case(body_case("diff_b.toml", replaced(kCube, "0.08]", "0.07]") + "rotating = false\n"));
  const std::string d = case_differences(a.text, b.text);
  CHECK_THAT(d, Catch::Contains("[[body]] translation = [ 0.0, 0.0, 0.07 ]") || Catch::Contains("[[body]] translation"));
  CHECK_THAT(d, Catch::Contains("[[body]] rotating = false (not in the run's case)"));
  CHECK(case_differences(a.text, a.text).empty());
}

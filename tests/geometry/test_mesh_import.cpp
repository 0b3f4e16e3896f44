// Reading users' meshes (read_mesh_file), placing them, and the checks that
// decide whether a grid can trust them (check_mesh, require_usable).
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "geometry/triangle_mesh.hpp"
#include "geometry_fixtures.hpp"
#include "mesh_fixtures.hpp"

using namespace tumble::geometry;
using namespace tumble::geometry::testing;
using V = Eigen::Vector3d;
using Catch::Matchers::Contains;

namespace {

// The message of the InputError that f throws ("" if it throws none).
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const tumble::InputError& e) {
    return e.what();
  }
  return "";
}

std::string refusal(const MeshReport& r, double h) {
  std::vector<std::string> warnings;
  return input_error([&] { require_usable(r, h, "case.toml:3: [vessel] mesh", warnings); });
}

}  // namespace

TEST_CASE("a cube and an icosphere read back from ASCII STL, binary STL and OBJ with merged vertices",
          "[geometry]") {
  const std::string dir = scratch_dir("mesh_import");
  const TriangleMesh cube = cube_mesh(V(0.1, -0.2, 0.3), 0.05);
  const TriangleMesh sphere = icosphere_mesh(0.1, 2);
  REQUIRE(sphere.vertices.size() == 162);
  REQUIRE(sphere.triangles.size() == 320);
  struct Case {
    const TriangleMesh* mesh;
    std::size_t vertices, triangles;
    double volume;  // closed form for the cube, the mesh's own for the sphere
  };
  const Case cases[] = {{&cube, 8, 12, 0.001}, {&sphere, 162, 320, check_mesh(sphere).signed_volume}};
  for (const Case& c : cases) {
    write_ascii_stl(*c.mesh, dir + "/ascii.stl");
    write_binary(*c.mesh, dir + "/binary.STL");  // extension case does not matter
    write_obj(*c.mesh, dir + "/shared.obj", c.mesh == &cube);
    for (const std::string name : {"ascii.stl", "binary.STL", "shared.obj"}) {
      INFO(name << " of " << c.triangles << " triangles");
      const TriangleMesh m = read_mesh_file(dir + "/" + name);
      CHECK(m.vertices.size() == c.vertices);
      CHECK(m.triangles.size() == c.triangles);
      const MeshReport r = check_mesh(m);
      CHECK(r.boundary_edges == 0);
      CHECK(r.holes == 0);
      CHECK(r.non_manifold_edges == 0);
      CHECK(r.flipped_triangles == 0);
      CHECK(r.degenerate_triangles == 0);
      // Binary STL stores float32: 1e-7 relative.
      CHECK(r.signed_volume == Approx(c.volume).epsilon(1e-6));
    }
  }
}

TEST_CASE("read_mesh_file refuses missing, empty, truncated and foreign files, naming them", "[geometry]") {
  const std::string dir = scratch_dir("mesh_bad_files");
  const auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir + "/" + name, std::ios::binary) << bytes;
    return dir + "/" + name;
  };
  const auto refused = [](const std::string& path, const std::string& why) {
    INFO(path);
    const std::string msg = input_error([&] { read_mesh_file(path); });
    CHECK_THAT(msg, Contains(path));
    CHECK_THAT(msg, Contains(why));
  };
  refused(dir + "/nowhere.stl", "no such mesh file");
  refused(dir, "not a regular file");
  refused(write("empty.stl", ""), "empty");
  refused(write("cube.ply", "ply\nformat ascii 1.0\nend_header\n"), "unknown mesh format '.ply'");

  write_binary(cube_mesh(V::Zero(), 1.0), dir + "/whole.stl");
  std::string bytes;
  {
    std::ifstream f(dir + "/whole.stl", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(f), {});
  }
  REQUIRE(bytes.size() == 84 + 12 * 50);
  // Some CAD tools start a binary STL's header with "solid": still binary.
  {
    const TriangleMesh m = read_mesh_file(write("solid_header.stl", "solid" + bytes.substr(5)));
    CHECK(m.vertices.size() == 8);
    CHECK(m.triangles.size() == 12);
  }
  refused(write("truncated.stl", bytes.substr(0, bytes.size() - 30)), "not a readable STL file");
  refused(write("header_only.stl", bytes.substr(0, 60)), "not a readable STL file");
  refused(write("prose.stl", "This is a note about the vessel, not a mesh. It has more than eighty-four "
                             "characters so that it looks like a binary STL header and a count.\n"),
          "not a readable STL file");
  // An ASCII STL without facets, and an OBJ without faces.
  refused(write("no_facets.stl", "solid nothing\nendsolid nothing\n"), dir + "/no_facets.stl");
  refused(write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), dir + "/points.obj");
}

TEST_CASE("placed scales, then turns about x, y, z in that order, then moves", "[geometry]") {
  TriangleMesh m;
  m.vertices = {V(1000, 0, 0), V(0, 1000, 0), V(0, 0, 1000)};
  m.triangles = {{0, 1, 2}};
  MeshPlacement p;
  p.scale = 0.001;
  p.rotation_deg = V(90, 0, 90);  // x: y -> z, z -> -y; then z: x -> y, y -> -x
  p.translation = V(0.5, 0, 0);
  const TriangleMesh q = placed(m, p);
  CHECK((q.vertices[0] - V(0.5, 1, 0)).norm() < 1e-15);
  CHECK((q.vertices[1] - V(0.5, 0, 1)).norm() < 1e-15);
  CHECK((q.vertices[2] - V(1.5, 0, 0)).norm() < 1e-15);
  CHECK(q.triangles == m.triangles);
}

TEST_CASE("check_mesh finds holes, duplicate vertices, flipped triangles and inverted volume", "[geometry]") {
  const TriangleMesh sphere = icosphere_mesh(0.1, 2);
  const MeshReport whole = check_mesh(sphere);
  // The polyhedron inscribed in the sphere: a little less than 4/3 pi r^3.
  CHECK(whole.signed_volume > 0.95 * 4.0 / 3.0 * M_PI * 1e-3);
  CHECK(whole.signed_volume < 4.0 / 3.0 * M_PI * 1e-3);
  CHECK(whole.bounds.hi.maxCoeff() == Approx(0.1).epsilon(1e-12));
  CHECK(whole.shortest_edge > 0.0);
  CHECK(whole.longest_edge >= whole.shortest_edge);

  SECTION("one triangle deleted: one hole, its longest edge across") {
    TriangleMesh m = sphere;
    const auto t = m.triangles[7];
    m.triangles.erase(m.triangles.begin() + 7);
    const MeshReport r = check_mesh(m);
    CHECK(r.boundary_edges == 3);
    CHECK(r.holes == 1);
    const double longest = std::max({(m.vertices[t[0]] - m.vertices[t[1]]).norm(),
                                     (m.vertices[t[1]] - m.vertices[t[2]]).norm(),
                                     (m.vertices[t[2]] - m.vertices[t[0]]).norm()});
    CHECK(r.largest_hole == Approx(longest).epsilon(1e-15));
    CHECK(r.flipped_triangles == 0);
  }
  SECTION("two separate holes are two loops") {
    TriangleMesh m = sphere;
    m.triangles.erase(m.triangles.begin() + 300);
    m.triangles.erase(m.triangles.begin() + 3);
    CHECK(check_mesh(m).holes == 2);
    CHECK(check_mesh(m).boundary_edges == 6);
  }
  SECTION("duplicated vertices leave no crack") {
    TriangleMesh m = sphere;
    for (auto& t : m.triangles)
      if (t[0] % 3 == 0) {
        m.vertices.push_back(m.vertices[t[0]]);
        t[0] = static_cast<int>(m.vertices.size()) - 1;
      }
    REQUIRE(m.vertices.size() > sphere.vertices.size());
    const MeshReport r = check_mesh(m);
    CHECK(r.boundary_edges == 0);
    CHECK(r.holes == 0);
    CHECK(r.flipped_triangles == 0);
    CHECK(r.signed_volume == Approx(whole.signed_volume).epsilon(1e-14));
  }
  SECTION("a few flipped triangles are counted") {
    TriangleMesh m = sphere;
    for (int k : {5, 70, 160, 299}) std::swap(m.triangles[k][1], m.triangles[k][2]);
    CHECK(check_mesh(m).flipped_triangles == 4);
  }
  SECTION("a fully flipped mesh has the negative volume and no flipped triangles") {
    TriangleMesh m = sphere;
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
    const MeshReport r = check_mesh(m);
    CHECK(r.signed_volume == Approx(-whole.signed_volume).epsilon(1e-14));
    CHECK(r.flipped_triangles == 0);
  }
  SECTION("a zero-area triangle and an edge of three triangles") {
    TriangleMesh m = sphere;
    const auto t = m.triangles[0];
    m.triangles.push_back({t[0], t[1], t[1]});  // repeated corner
    m.vertices.push_back(V(0, 0, 0));
    m.triangles.push_back({t[0], t[1], static_cast<int>(m.vertices.size()) - 1});  // a fin on edge t0-t1
    const MeshReport r = check_mesh(m);
    CHECK(r.degenerate_triangles == 1);
    CHECK(r.non_manifold_edges == 1);
  }
}

TEST_CASE("require_usable refuses meshes a grid cannot trust, and warns of what it accepts", "[geometry]") {
  const double h = 0.002;
  const TriangleMesh sphere = icosphere_mesh(0.1, 2);
  std::vector<std::string> warnings;
  require_usable(check_mesh(sphere), h, "case.toml:3: [vessel] mesh", warnings);
  CHECK(warnings.empty());

  CHECK_THAT(refusal(check_mesh(TriangleMesh{}), h), Contains("case.toml:3: [vessel] mesh: the mesh has no triangles"));

  TriangleMesh holed = sphere;
  holed.triangles.erase(holed.triangles.begin() + 7);
  const MeshReport hr = check_mesh(holed);
  char size[32];
  std::snprintf(size, sizeof size, "%.3g m across", hr.largest_hole);
  const std::string msg = refusal(hr, h);
  CHECK_THAT(msg, Contains("case.toml:3: [vessel] mesh: the mesh has 1 hole"));
  CHECK_THAT(msg, Contains(size));
  // The same hole is accepted, with a warning, on a grid coarser than it.
  warnings.clear();
  require_usable(hr, 1.5 * hr.largest_hole, "m", warnings);
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Contains("1 small holes"));

  TriangleMesh square;
  square.vertices = {V(0, 0, 0), V(0.2, 0, 0), V(0.2, 0.2, 0), V(0, 0.2, 0)};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  CHECK_THAT(refusal(check_mesh(square), h), Contains("encloses no volume"));

  const MeshReport small = check_mesh(cube_mesh(V::Zero(), 1.5 * h));  // 3 h wide
  CHECK_THAT(refusal(small, h), Contains("too coarse"));
  CHECK(refusal(check_mesh(cube_mesh(V::Zero(), 2.5 * h)), h).empty());

  TriangleMesh inverted = sphere;
  for (int k = 0; k < 320; ++k)
    if (k != 11) std::swap(inverted.triangles[k][1], inverted.triangles[k][2]);
  warnings.clear();
  require_usable(check_mesh(inverted), h, "m", warnings);
  CHECK(warnings.size() == 2);  // inwards, and one triangle against its neighbours
}

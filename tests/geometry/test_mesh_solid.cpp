// Triangle meshes as solids (make_mesh_solid): exact distances, the
// winding-number sign and its robustness to holes, duplicate vertices and
// flipped triangles, voxelised volumes, and the tote read back from STL
// against the exact tote.
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "core/error.hpp"
#include "geometry/exact_surfaces.hpp"
#include "geometry/mesh_solid.hpp"
#include "geometry/mesh_tree.hpp"
#include "geometry/sdf_grid.hpp"
#include "geometry/tote_blender.hpp"
#include "geometry_fixtures.hpp"
#include "mesh_fixtures.hpp"

using namespace tumble::geometry;
using namespace tumble::geometry::testing;
using V = Eigen::Vector3d;

namespace {

std::vector<V> random_points(int n, double half, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-half, half);
  std::vector<V> p(n);
  for (auto& q : p) q = V(u(rng), u(rng), u(rng));
  return p;
}

// The winding number as the plain sum over all triangles, for the tree's.
double direct_winding(const TriangleMesh& m, const V& p) {
  double omega = 0;
  for (const auto& t : m.triangles)
    omega += detail::solid_angle(p, {m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]});
  return omega / (4 * M_PI);
}

double longest_edge(const TriangleMesh& m, const std::array<int, 3>& t) {
  return std::max({(m.vertices[t[0]] - m.vertices[t[1]]).norm(), (m.vertices[t[1]] - m.vertices[t[2]]).norm(),
                   (m.vertices[t[2]] - m.vertices[t[0]]).norm()});
}

}  // namespace

TEST_CASE("mesh solid of a cube is the exact box distance inside and outside", "[geometry]") {
  const V c(0.02, -0.01, 0.03);
  const double half = 0.05;
  const SolidPtr mesh = make_mesh_solid(cube_mesh(c, half));
  const SolidPtr box = make_box(c, V::Constant(half));
  int inside = 0;
  for (const V& q : random_points(4000, 0.15, 1)) {
    const V p = c + q;
    const double exact = box->distance(p);
    inside += exact < 0;
    INFO("p = " << p.transpose());
    CHECK(std::abs(mesh->distance(p) - exact) <= 1e-12 * std::abs(exact));
  }
  CHECK(inside > 100);
  // Faces, edges, corners and far away.
  for (const V& q : {V(0.07, 0, 0), V(0.07, 0.07, 0), V(0.07, 0.07, -0.07), V(0, 0, 0.049), V(0, 0, 0), V(3, -2, 1)})
    CHECK(std::abs(mesh->distance(c + q) - box->distance(c + q)) <= 1e-12 * std::abs(box->distance(c + q)));
}

TEST_CASE("mesh solid of an icosphere is the sphere's distance within the polyhedral error", "[geometry]") {
  const double r = 0.1;
  const TriangleMesh m = icosphere_mesh(r, 3);
  // Every vertex is on the sphere, so the two surfaces are at most the
  // largest sagitta apart: r minus the least distance of a face plane from
  // the centre (each face's circumcentre lies inside it).
  double sagitta = 0;
  for (const auto& t : m.triangles) {
    const V n = (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
    sagitta = std::max(sagitta, r - n.dot(m.vertices[t[0]]));
  }
  const SolidPtr s = make_mesh_solid(m);
  for (const V& p : random_points(3000, 0.2, 2)) {
    const double exact = p.norm() - r;
    INFO("p = " << p.transpose());
    CHECK(std::abs(s->distance(p) - exact) <= sagitta * (1 + 1e-9));
  }
}

TEST_CASE("mesh winding number is 1 inside and 0 outside, as the direct sum", "[geometry]") {
  const TriangleMesh m = icosphere_mesh(0.1, 3);
  const SolidPtr s = make_mesh_solid(m);
  double worst_tree = 0, worst_direct = 0;
  for (const V& p : random_points(2000, 0.2, 3)) {
    if (std::abs(p.norm() - 0.1) < 2e-3) continue;  // the sliver between sphere and polyhedron
    const double w = winding_number(*s, p), expect = p.norm() < 0.1 ? 1.0 : 0.0;
    worst_tree = std::max(worst_tree, std::abs(w - expect));
    worst_direct = std::max(worst_direct, std::abs(direct_winding(m, p) - expect));
  }
  std::printf("[geometry] icosphere winding number: worst error %.2e (tree), %.2e (direct sum)\n", worst_tree,
              worst_direct);
  CHECK(worst_direct < 1e-12);
  CHECK(worst_tree < 0.01);
  CHECK_THROWS_AS(winding_number(*make_box(V::Zero(), V::Ones()), V::Zero()), std::invalid_argument);
  CHECK_THROWS_AS(make_mesh_solid(TriangleMesh{}), tumble::InputError);
}

TEST_CASE("the mesh sign survives a hole, duplicate vertices, flipped triangles and inversion", "[geometry]") {
  const TriangleMesh sphere = icosphere_mesh(0.1, 3);
  const SolidPtr intact = make_mesh_solid(sphere);
  const std::vector<V> points = random_points(3000, 0.15, 4);
  // Points the variant's damage could excuse: within two triangle sizes of
  // the damaged triangles.
  const auto compare = [&](const TriangleMesh& m, const std::vector<int>& damaged) {
    const SolidPtr s = make_mesh_solid(m);
    int checked = 0;
    for (const V& p : points) {
      bool near = false;
      for (int t : damaged) {
        const auto& tri = sphere.triangles[t];
        const V centroid = (sphere.vertices[tri[0]] + sphere.vertices[tri[1]] + sphere.vertices[tri[2]]) / 3;
        near = near || (p - centroid).norm() < 2.5 * longest_edge(sphere, tri);
      }
      const double d = intact->distance(p);
      if (near || std::abs(d) < 1e-12) continue;
      ++checked;
      INFO("p = " << p.transpose() << ", intact distance " << d);
      REQUIRE((s->distance(p) < 0) == (d < 0));
    }
    CHECK(checked > 2500);
  };
  SECTION("one triangle deleted") {
    TriangleMesh m = sphere;
    m.triangles.erase(m.triangles.begin() + 100);
    compare(m, {100});
  }
  SECTION("duplicate vertices") {
    TriangleMesh m = sphere;
    for (auto& t : m.triangles)
      if (t[1] % 2 == 0) {
        m.vertices.push_back(m.vertices[t[1]]);
        t[1] = static_cast<int>(m.vertices.size()) - 1;
      }
    compare(m, {});
  }
  SECTION("a few triangles flipped: repaired, so no point is excused") {
    TriangleMesh m = sphere;
    for (int k : {3, 200, 555, 1000}) std::swap(m.triangles[k][1], m.triangles[k][2]);
    compare(m, {});
  }
  SECTION("every triangle flipped") {
    TriangleMesh m = sphere;
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
    compare(m, {});
    CHECK(winding_number(*make_mesh_solid(m), V::Zero()) == Approx(1.0).epsilon(1e-2));
  }
}

TEST_CASE("a voxelised mesh cube has the cube's volume within 0.1 percent", "[geometry]") {
  const double half = 0.05, h = 1e-3;
  const SolidPtr s = make_mesh_solid(cube_mesh(V(0.001, 0.002, -0.003), half));
  const SdfGrid g = voxelise(*s, {V::Constant(-half), V::Constant(half)}, h, grid_margin_cells * h);
  const double exact = std::pow(2 * half, 3);
  const double v = solid_volume(g);
  std::printf("[geometry] mesh cube, %.0f mm grid: solid volume %.6e m^3, exact %.6e, relative error %.2e\n",
              h * 1e3, v, exact, (v - exact) / exact);
  CHECK(std::abs(v - exact) / exact < 1e-3);
}

TEST_CASE("the tote written as STL and read back voxelises as the exact tote", "[geometry]") {
  const ToteParams t;
  const std::string path = scratch_dir("mesh_tote") + "/tote.stl";
  write_binary_stl(tote_surface(t), "default tote", path);
  const TriangleMesh m = read_mesh_file(path);
  CHECK(m.vertices.size() == 12);
  CHECK(m.triangles.size() == 20);
  const MeshReport r = check_mesh(m);
  CHECK(r.holes == 0);
  // tote_surface faces into the cavity: the volume counts negative.
  CHECK(r.signed_volume == Approx(-tote_volume_closed_form(t)).epsilon(1e-6));

  const double h = 2e-3;
  const SdfGrid mesh_grid = voxelise(*make_mesh_solid(m), tote_bounds(t), h, grid_margin_cells * h);
  const SdfGrid exact_grid = voxelise(*make_tote_cavity(t), tote_bounds(t), h, grid_margin_cells * h);
  REQUIRE(mesh_grid.phi.size() == exact_grid.phi.size());
  const double exact = tote_volume_closed_form(t), v = solid_volume(mesh_grid);
  double worst = 0;
  std::size_t near = 0;
  for (std::size_t k = 0; k < exact_grid.phi.size(); ++k)
    if (std::abs(exact_grid.phi[k]) < 3 * h) {
      ++near;
      worst = std::max(worst, std::abs(mesh_grid.phi[k] - exact_grid.phi[k]));
    }
  std::printf("[geometry] tote from STL, 2 mm grid: volume %.6f L (closed form %.6f L, relative %.2e); "
              "%zu nodes within 3 h of the wall, worst difference from the exact grid %.2e m\n",
              v * 1e3, exact * 1e3, (v - exact) / exact, near, worst);
  CHECK(std::abs(v - exact) / exact < 1e-3);
  CHECK(near > 100000);
  CHECK(worst < 0.1 * h);
}

// Hidden (run by name, "[.mesh-timing]"): the voxelising time of fine meshes
// over study-sized grids: a sphere (the worst case for the distance tree:
// from near its centre every triangle is about equally far) and the default
// tote with each face split into 256 triangles.
TEST_CASE("mesh voxelise timing: 5120-triangle sphere and tote, 2 mm", "[.mesh-timing]") {
  const auto timed = [](const char* what, const TriangleMesh& m, const BoundingBox& box) {
    const SolidPtr s = make_mesh_solid(m);
    const auto t0 = std::chrono::steady_clock::now();
    const SdfGrid g = voxelise(*s, box, 2e-3, 0.0);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("[geometry] voxelise of %s (%zu triangles): %zu nodes in %.2f s (%.2f us per node)\n", what,
                m.triangles.size(), g.phi.size(), sec, sec / g.phi.size() * 1e6);
    CHECK(g.phi.size() > 3000000);
  };
  timed("an icosphere of radius 0.12 m in a 0.3 m box", icosphere_mesh(0.12, 4),
        {V::Constant(-0.15), V::Constant(0.15)});
  TriangleMesh tote;
  {
    const SurfaceMesh t = tote_surface(ToteParams{});
    tote.vertices = t.vertices;
    tote.triangles = t.triangles;
  }
  for (int level = 0; level < 4; ++level) {  // each triangle into 4, flat
    TriangleMesh finer;
    finer.vertices = tote.vertices;
    std::map<std::pair<int, int>, int> middle;
    const auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      finer.vertices.push_back(0.5 * (finer.vertices[a] + finer.vertices[b]));
      return middle[key] = static_cast<int>(finer.vertices.size()) - 1;
    };
    for (const auto& f : tote.triangles) {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      finer.triangles.push_back({f[0], ab, ca});
      finer.triangles.push_back({f[1], bc, ab});
      finer.triangles.push_back({f[2], ca, bc});
      finer.triangles.push_back({ab, bc, ca});
    }
    tote = finer;
  }
  timed("the default tote, 0.25 x 0.25 x 0.305 m plus 5 cells", tote, expanded(tote_bounds(ToteParams{}), 0.01));
  // The two queries apart, on one thread.
  const detail::MeshTree tree = [] {
    const TriangleMesh m = icosphere_mesh(0.12, 4);
    std::vector<detail::Triangle> t;
    for (const auto& f : m.triangles) t.push_back({m.vertices[f[0]], m.vertices[f[1]], m.vertices[f[2]]});
    return detail::MeshTree(t);
  }();
  const std::vector<V> pts = random_points(200000, 0.15, 9);
  double sink = 0;
  auto t1 = std::chrono::steady_clock::now();
  for (const V& p : pts) sink += tree.squared_distance(p);
  auto t2 = std::chrono::steady_clock::now();
  for (const V& p : pts) sink += tree.winding_number(p);
  auto t3 = std::chrono::steady_clock::now();
  std::printf("[geometry] per query, one thread: distance %.2f us, winding number %.2f us (%g)\n",
              std::chrono::duration<double>(t2 - t1).count() / pts.size() * 1e6,
              std::chrono::duration<double>(t3 - t2).count() / pts.size() * 1e6, sink);
}

// The signed-distance grid as a wall, on every backend:
//  - sampled on the device it gives what the host gives (same interpolation),
//    and near a flat wall it reproduces the exact distance (a linear field is
//    interpolated exactly by the trilinear scheme);
//  - a particle pressed onto the flat outlet of the tote grid feels the same
//    force (normal and tangential, after a tangential motion) as on an exact
//    plane at the same place, within 1 % (measured: far below).
#include <catch2/catch.hpp>

#include <random>

#include "geometry/grid_sampling.hpp"
#include "integration/simulation.hpp"
#include "support/scenarios.hpp"
#include "support/tote_grid.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

namespace {

// The grid comes voxelised from tests/support/tote_grid (host only: Eigen),
// as the grid wall's node values and gradients.
template <class Space>
std::vector<geometry::GridSample> sample_on_device(const WallInput& g, const std::vector<Vec3>& points) {
  const int n = static_cast<int>(points.size());
  Kokkos::View<double*, Space> phi("phi", g.phi.size()), grad("grad", g.grad.size());
  Kokkos::View<Vec3*, Space> p("points", n);
  Kokkos::View<geometry::GridSample*, Space> out("samples", n);
  auto hphi = Kokkos::create_mirror_view(phi);
  auto hgrad = Kokkos::create_mirror_view(grad);
  auto hp = Kokkos::create_mirror_view(p);
  std::copy(g.phi.begin(), g.phi.end(), hphi.data());
  std::copy(g.grad.begin(), g.grad.end(), hgrad.data());
  for (int i = 0; i < n; ++i) hp(i) = points[i];
  Kokkos::deep_copy(phi, hphi);
  Kokkos::deep_copy(grad, hgrad);
  Kokkos::deep_copy(p, hp);
  const geometry::GridShape shape = g.spec.grid;
  Kokkos::parallel_for(
      "tumble::test::sample_grid", Kokkos::RangePolicy<Space>(0, n),
      KOKKOS_LAMBDA(int i) { out(i) = geometry::sample_grid(shape, phi.data(), grad.data(), p(i)); });
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), out);
  return std::vector<geometry::GridSample>(h.data(), h.data() + n);
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("grid sampled on the device matches the host and the exact flat walls", "[blender]",
                        tumble::EnabledBackends) {
  const WallInput& g = test::tote_grid_wall();
  const test::ToteSize p = test::default_tote_size();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> across(-0.08, 0.08), depth(0.0, 0.004);
  // Points within 4 mm of the lid and of the side walls of the bin, away from
  // edges: there the exact distance is linear.
  std::vector<Vec3> points;
  std::vector<double> exact;
  for (int i = 0; i < 500; ++i) {
    const double a = across(rng), b = across(rng) * 0.5 + 0.0775, d = depth(rng) + 1e-4;
    points.push_back({a, across(rng), p.bin_height - d});  // below the lid
    exact.push_back(d);
    points.push_back({0.5 * p.bin_width - d, a, b});  // inside the +x wall
    exact.push_back(d);
  }
  const auto device = sample_on_device<TestType>(g, points);
  const auto host_samples = test::sample_tote_grid_on_host(points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& host = host_samples[i];
    CHECK(device[i].inside);
    CHECK(device[i].phi == Approx(host.phi).margin(1e-14));
    CHECK(device[i].phi == Approx(exact[i]).margin(1e-12));
    CHECK(device[i].gradient.x == Approx(host.gradient.x).margin(1e-12));
    CHECK(device[i].gradient.z == Approx(host.gradient.z).margin(1e-12));
  }
}

TEMPLATE_LIST_TEST_CASE("a particle on the flat grid outlet feels the force of an exact plane", "[blender]",
                        tumble::EnabledBackends) {
  const test::ToteSize tote = test::default_tote_size();
  const double floor = -tote.hopper_height, r = 0.002;
  const laws::Material glass = test::soft_glass();
  for (double overlap : {2e-6, 2e-5, 1e-4}) {
    for (double x : {0.0, 0.0013, -0.0171}) {  // on and between grid nodes
      auto make = [&](bool on_grid) {
        Model m;
        m.particle_materials = {glass};
        m.wall_materials = {glass};
        m.particle_particle = test::with_restitution(0.9, 0.3, 0.01);
        m.particle_wall = m.particle_particle;
        m.gravity = {0, 0, 0};
        m.dt = 1e-5;
        m.skin = 0.4 * r;
        m.particles = {test::sphere({x, 0.3 * x, floor + r - overlap}, {0.01, 0.003, -0.02}, r, {1.0, -2.0, 0.5})};
        if (on_grid) m.walls = {test::tote_grid_wall()};
        else m.walls = {test::plane({0, 0, floor}, {0, 0, 1})};
        return m;
      };
      Simulation<TestType> grid(make(true)), plane(make(false));
      grid.run_steps(3);
      plane.run_steps(3);
      const HostParticles a = grid.download(), b = plane.download();
      INFO("overlap " << overlap << ", x " << x);
      const double scale = std::sqrt(b.force[0] * b.force[0] + b.force[1] * b.force[1] + b.force[2] * b.force[2]);
      REQUIRE(scale > 0);
      for (int k = 0; k < 3; ++k) {
        CHECK(a.force[k] == Approx(b.force[k]).margin(0.01 * scale));
        CHECK(a.torque[k] == Approx(b.torque[k]).margin(0.01 * scale * r));
      }
    }
  }
}

// The per-contact log (contacts/contact_log.hpp, Simulation::contacts): the
// contacts.csv of explicit cases. Checked against independent computations
// from the downloaded state, on every backend and in every accumulation
// layout (full list, half list, atomic):
//  - the records of each particle add up, with its weight, to the force
//    the integrator used (HostParticles::force), and their tangential
//    forces times the levers to its torque;
//  - each touching pair (found by brute force from the positions) is
//    reported exactly once, lower id first, with the overlap R_a + R_b - |d|
//    and the unit normal d / |d|; each wall contact with r - distance;
//  - keeping the log changes nothing in the run (bitwise);
//  - the three layouts report the same contacts.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "integration/simulation.hpp"
#include "support/scenarios.hpp"
#include "support/touching_pairs.hpp"
#include "tumble/backend_list.hpp"
#include "support/precision.hpp"

using namespace tumble;

namespace {

constexpr double r = 0.002;

// A 3 x 2 x 2 block of slightly overlapping spheres in the corner of a floor
// and a side wall, moving and spinning in different directions, so that
// pairs and walls carry normal and tangential forces.
Model block_model(Accumulation mode, PairList list, bool record) {
  Model model = test::one_material_model(test::soft_glass(), 0.4);
  model.walls = {test::plane({0, 0, 0}, {0, 0, 1}, "floor"), test::plane({0.00005, 0, 0}, {1, 0, 0}, "side")};
  model.dt = 1e-5;
  model.skin = 0.4 * r;
  model.accumulation = mode;
  model.pair_list = list;
  model.record_contacts = record;
  int k = 0;
  for (int ix = 0; ix < 3; ++ix)
    for (int iy = 0; iy < 2; ++iy)
      for (int iz = 0; iz < 2; ++iz, ++k) {
        const Vec3 x{r + 1.96 * r * ix, 1.97 * r * iy, 0.98 * r + 1.95 * r * iz};
        const Vec3 v{0.05 * std::sin(1.3 * k), 0.04 * std::cos(0.7 * k), -0.03 * std::sin(2.1 * k)};
        const Vec3 w{20.0 * std::cos(0.9 * k), -15.0 * std::sin(1.7 * k), 10.0 * std::cos(2.9 * k)};
        model.particles.push_back(test::sphere(x, v, r, w));
      }
  return model;
}

Vec3 at(const std::vector<double>& a, int i) { return {a[3 * i], a[3 * i + 1], a[3 * i + 2]}; }
Vec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// Checks the records of `sim` against its downloaded state; returns them.
template <class Space>
std::vector<ContactRecord> check_log(const Simulation<Space>& sim) {
  const HostParticles h = sim.download();
  const Model& model = sim.model();
  const std::vector<ContactRecord> log = sim.contacts();
  std::vector<int> index(h.n);
  for (int i = 0; i < h.n; ++i) index[h.id[i]] = i;
  const double m = test::sphere_mass(test::soft_glass(), r);
  std::vector<Vec3> force(h.n), torque(h.n);
  for (int id = 0; id < h.n; ++id) force[id] = m * model.gravity;
  double scale = m * 9.81;
  int pairs = 0;
  for (const ContactRecord& c : log) {
    const Vec3 n = vec(c.normal), ft = vec(c.tangential);
    CHECK(std::abs(norm(n) - 1.0) < test::law_tolerance(1e-12, 4.0));
    CHECK(c.overlap > 0.0);
    CHECK(c.normal_force >= 0.0);
    // With the law in float F_t = F + |F_n| n is rounded against |F_n|.
    const double ft_scale = norm(ft) + (test::law_in_float ? c.normal_force : 0.0) + 1e-30;
    CHECK(dot(ft, n) == Approx(0.0).margin(test::law_tolerance(1e-9, 8.0) * ft_scale));
    scale = std::max(scale, c.normal_force);
    const Vec3 on_a = ft - c.normal_force * n;
    force[c.a] += on_a;
    torque[c.a] += cross(r * n, ft);
    const Vec3 xa = at(h.x, index[c.a]);
    if (c.wall < 0) {
      ++pairs;
      REQUIRE(c.a < c.b);
      force[c.b] += -1.0 * on_a;
      torque[c.b] += cross(r * n, ft);  // lever -R n, force -F_t
      const Vec3 d = at(h.x, index[c.b]) - xa;
      CHECK(c.overlap == Approx(2.0 * r - norm(d)).epsilon(test::law_tolerance(1e-9, 4.0)));
      CHECK(norm(n - (1.0 / norm(d)) * d) < test::law_tolerance(1e-12, 4.0));
    } else {
      REQUIRE(c.wall < static_cast<int>(model.walls.size()));
      const WallSpec& w = model.walls[c.wall].spec;
      CHECK(c.overlap == Approx(r - dot(xa - w.point, w.normal)).epsilon(test::law_tolerance(1e-9, 4.0)));
      CHECK(norm(n + w.normal) < test::law_tolerance(1e-12, 4.0));  // towards the wall
    }
  }
  // Every touching pair once.
  CHECK(pairs == test::touching_pairs(h));
  for (int id = 0; id < h.n; ++id) {
    const int i = index[id];
    // The log is in double, the state's force in the state's precision.
    CHECK(norm(force[id] - at(h.force, i)) < test::state_tolerance(1e-10) * scale);
    CHECK(norm(torque[id] - at(h.torque, i)) < test::state_tolerance(1e-10) * scale * r);
  }
  return log;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("the contact log adds up to each particle's force and torque, each contact once",
                        "[physics]", tumble::EnabledBackends) {
  const std::vector<std::pair<Accumulation, PairList>> layouts = {{Accumulation::deterministic, PairList::full},
                                                                  {Accumulation::deterministic, PairList::half},
                                                                  {Accumulation::atomic, PairList::automatic}};
  std::vector<std::vector<ContactRecord>> logs;
  for (const auto& [mode, list] : layouts) {
    Simulation<TestType> sim(block_model(mode, list, true));
    INFO("layout " << logs.size() << (sim.half_list() ? " (half list)" : " (full list)"));
    check_log(sim);  // the first evaluation, from the constructor
    sim.run_steps(37);
    const auto log = check_log(sim);
    CHECK(std::count_if(log.begin(), log.end(), [](const ContactRecord& c) { return c.wall < 0; }) > 5);
    CHECK(std::count_if(log.begin(), log.end(), [](const ContactRecord& c) { return c.wall == 0; }) >= 6);
    CHECK(std::count_if(log.begin(), log.end(), [](const ContactRecord& c) { return c.wall == 1; }) >= 2);
    // A re-ordering rebuild empties the log until the next evaluation.
    sim.rebuild_now(true);
    CHECK(sim.contacts().empty());
    sim.run_steps(3);
    logs.push_back(check_log(sim));
  }
  // The layouts differ only in the order of the sums.
  for (std::size_t k = 1; k < logs.size(); ++k) {
    REQUIRE(logs[k].size() == logs[0].size());
    for (std::size_t c = 0; c < logs[0].size(); ++c) {
      const ContactRecord &x = logs[0][c], &y = logs[k][c];
      CHECK(x.a == y.a);
      CHECK(x.b == y.b);
      CHECK(x.wall == y.wall);
      // Mixed precision: the layouts round different partial sums to float.
      const double tol = test::state_tolerance(1e-9, 64.0);
      CHECK(y.overlap == Approx(x.overlap).epsilon(tol));
      CHECK(y.normal_force == Approx(x.normal_force).epsilon(tol));
      CHECK(norm(vec(y.tangential) - vec(x.tangential)) <= tol * x.normal_force + 1e-15);
    }
  }
}

TEMPLATE_LIST_TEST_CASE("keeping the contact log changes nothing in the run", "[physics]", tumble::EnabledBackends) {
  for (const auto list : {PairList::full, PairList::half}) {
    Simulation<TestType> logged(block_model(Accumulation::deterministic, list, true));
    Simulation<TestType> plain(block_model(Accumulation::deterministic, list, false));
    logged.run_steps(60);
    plain.run_steps(60);
    const HostParticles a = logged.download(), b = plain.download();
    CHECK(a.x == b.x);
    CHECK(a.v == b.v);
    CHECK(a.w == b.w);
    CHECK(a.force == b.force);
    CHECK_THROWS_AS(plain.contacts(), std::logic_error);
    // After a restore the forces are the file's: no evaluation to report.
    logged.restore(plain.checkpoint());
    CHECK(logged.contacts().empty());
    logged.run_steps(1);
    CHECK(!logged.contacts().empty());
  }
}

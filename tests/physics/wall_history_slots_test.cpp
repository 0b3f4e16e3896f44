// The wall contacts keep their tangential history in a few tagged slots per
// particle (walls/wall_forces.hpp), not one per particle and wall. Checked
// against the independent layout it replaces: with the touching walls alone
// (fewer walls than slots, so every wall has a slot of its own) the same
// spheres must move the same way when eight walls they never touch are
// added between them, through a re-ordering and a checkpoint; and a sphere
// held by more walls than it has slots must have the extra contacts counted.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "integration/simulation.hpp"
#include "support/precision.hpp"
#include "support/scenarios.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

namespace {

constexpr double radius = 0.002;

// Three spinning spheres at the corner of floor z = 0 and walls x = 0 and
// y = 0: one in the corner (three walls), one on the edge of floor and
// x = 0 (two), one on the floor alone. Their spin loads the tangential
// springs of every contact. With `far_walls`, eight planes that no sphere
// comes near are put before, between and after the three, so the touching
// walls are 1, 5 and 9 of 11.
Model corner(bool far_walls) {
  const double r = radius, d = r - 4e-6;
  Model model = test::one_material_model(test::soft_glass(), 0.3);
  model.dt = 1e-5;
  model.skin = 0.5 * r;
  // No re-ordering until the test asks for one, so that the first one
  // really permutes them (listed against the cells' order).
  model.reorder_every = 0;
  model.particles = {test::sphere({0.02, 0.03, d}, {0, 0, 0}, r, {2, 1, -3}),
                     test::sphere({d, 0.02, d}, {0, 0, 0}, r, {-1, 2, 4}),
                     test::sphere({d, d, d}, {0, 0, 0}, r, {3, -2, 1})};
  const std::vector<WallInput> touching = {test::plane({0, 0, 0}, {0, 0, 1}, "floor"),
                                           test::plane({0, 0, 0}, {1, 0, 0}, "x0"),
                                           test::plane({0, 0, 0}, {0, 1, 0}, "y0")};
  if (!far_walls) {
    model.walls = touching;
    return model;
  }
  const auto far = [](double offset, Vec3 n) { return test::plane({offset * -n.x, offset * -n.y, offset * -n.z}, n, "far"); };
  model.walls = {far(0.5, {0, 0, -1}), touching[0], far(0.5, {-1, 0, 0}), far(0.5, {0, -1, 0}),
                 far(0.7, {-0.6, -0.8, 0}), touching[1], far(0.7, {0, -0.6, -0.8}), far(0.9, {-0.8, 0, -0.6}),
                 far(0.6, {-0.48, -0.6, -0.64}), touching[2], far(1.0, {0.6, -0.8, 0})};
  return model;
}

// The wall-history rows of a checkpoint ([n * walls][3], rows by particle
// index and wall) for the given walls, by particle id.
std::vector<double> history_rows(const SimulationCheckpoint& c, int walls, const std::vector<int>& wall_indices) {
  const auto& id = c.arrays.int64s.at("id").values;
  const auto& h = c.arrays.reals.at("wall_history").values;
  std::vector<double> rows(std::size_t(c.n) * wall_indices.size() * 3);
  for (int i = 0; i < c.n; ++i)
    for (std::size_t w = 0; w < wall_indices.size(); ++w)
      for (int k = 0; k < 3; ++k)
        rows[(std::size_t(id[i]) * wall_indices.size() + w) * 3 + k] =
            h[(std::size_t(i) * walls + wall_indices[w]) * 3 + k];
  return rows;
}

template <class Space>
void require_same_motion(const Simulation<Space>& expected, const Simulation<Space>& got) {
  const HostParticles a = expected.download(), b = got.download();
  REQUIRE(a.n == b.n);
  for (int i = 0; i < a.n; ++i) {
    int j = 0;
    while (b.id[j] != a.id[i]) ++j;
    for (int k = 0; k < 3; ++k) {
      INFO("id " << a.id[i] << " component " << k);
      // The GPU's lanes may sum the three walls in another order with the
      // far walls between them: a few roundings, not a lost history.
      CHECK(b.force[3 * j + k] == Approx(a.force[3 * i + k]).epsilon(1e-12).margin(1e-15));
      CHECK(b.torque[3 * j + k] == Approx(a.torque[3 * i + k]).epsilon(1e-12).margin(1e-18));
      CHECK(b.x[3 * j + k] == Approx(a.x[3 * i + k]).margin(1e-15));
    }
  }
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("wall history in tagged slots: walls that are never touched change nothing", "[physics]",
                        tumble::EnabledBackends) {
  Simulation<TestType> direct(corner(false));  // 3 walls: a slot for each
  Simulation<TestType> slotted(corner(true));  // 11 walls in 3 slots
  direct.run_steps(40);
  slotted.run_steps(40);
  // The springs are loaded, and the checkpoint's rows of the touching
  // walls hold the same histories in both layouts.
  const std::vector<double> want = history_rows(direct.checkpoint(), 3, {0, 1, 2});
  double loaded = 0;
  for (double h : want) loaded += std::fabs(h);
  REQUIRE(loaded > 0);
  const std::vector<double> got = history_rows(slotted.checkpoint(), 11, {1, 5, 9});
  REQUIRE(got.size() == want.size());
  for (std::size_t e = 0; e < want.size(); ++e) {
    INFO("row " << e / 3 << " component " << e % 3);
    CHECK(got[e] == Approx(want[e]).epsilon(test::state_tolerance(1e-12)).margin(1e-18));
  }
  // The far walls' rows are zeros.
  for (double h : history_rows(slotted.checkpoint(), 11, {0, 2, 3, 4, 6, 7, 8, 10})) CHECK(h == 0.0);
  require_same_motion(direct, slotted);

  // A re-ordering moves the slots and their tags with the particles.
  slotted.rebuild_now(true);
  direct.run_steps(40);
  slotted.run_steps(40);
  require_same_motion(direct, slotted);

  // A checkpoint restores the slots from the per-wall rows.
  Simulation<TestType> resumed(corner(true));
  resumed.restore(slotted.checkpoint());
  direct.run_steps(40);
  slotted.run_steps(40);
  resumed.run_steps(40);
  require_same_motion(direct, resumed);
  require_same_motion(slotted, resumed);
  CHECK(slotted.wall_history_lost() == 0);
  CHECK(resumed.wall_history_lost() == 0);
}

TEMPLATE_LIST_TEST_CASE("a sphere touching more walls than it has history slots has the extra contacts counted",
                        "[physics]", tumble::EnabledBackends) {
  // A spinning sphere squeezed between the six faces of a cube: six
  // contacts, four slots. Each force evaluation counts the two contacts
  // left without a slot; the normal forces cancel whatever happens to the
  // tangential history.
  const double r = radius, h = r - 2e-6;
  std::vector<WallInput> faces;
  for (int axis = 0; axis < 3; ++axis)
    for (const double s : {1.0, -1.0}) {
      Vec3 n{0, 0, 0};
      (axis == 0 ? n.x : axis == 1 ? n.y : n.z) = s;
      faces.push_back(test::plane({-h * n.x, -h * n.y, -h * n.z}, n, "face"));
    }
  Model model = test::still_sphere_model(faces, {0, 0, 0}, r, 1e-6);
  model.particles[0].w = {5, -3, 2};
  Simulation<TestType> sim(model);
  const long before = sim.wall_history_lost();
  REQUIRE(before > 0);
  sim.run_steps(25);
  CHECK(sim.wall_history_lost() - before == 2 * 25);
  // Still at the centre: opposite faces push and rub equally (the lost
  // pair alike on the CPU, whose first four faces take the slots); 1 nm is
  // 1/2000 of the 2 um overlap, far above the rounding of 25 steps.
  const HostParticles p = sim.download();
  for (int k = 0; k < 3; ++k) CHECK(std::fabs(p.x[k]) < 1e-9);

  // Four faces (two opposite pairs) fit the slots: nothing is lost.
  model.walls.resize(4);
  Simulation<TestType> fits(model);
  fits.run_steps(25);
  CHECK(fits.wall_history_lost() == 0);
}

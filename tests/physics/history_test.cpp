// Contact history survives neighbour-list rebuilds and particle re-ordering:
// a row of spheres pressed onto a plane and sheared; forcing a rebuild with
// re-ordering in the middle of the tangential loading must leave the
// trajectory unchanged (the history is carried by global ids). A run that
// lost the history would see the tangential spring reset to zero.
#include <catch2/catch.hpp>

#include <array>
#include <map>
#include <utility>

#include "integration/simulation.hpp"
#include "support/scenarios.hpp"
#include "tumble/backend_list.hpp"
#include "support/precision.hpp"

using namespace tumble;

namespace {

Model sheared_row(Accumulation mode, PairList layout = PairList::automatic) {
  const double r = 0.002;
  const laws::Material glass = test::soft_glass();
  Model model;
  model.accumulation = mode;
  model.pair_list = layout;
  model.particle_materials = {glass};
  model.wall_materials = {glass};
  model.particle_particle = test::with_restitution(0.5, 0.5, 0.0);
  model.particle_wall = model.particle_particle;
  model.dt = 1e-5;
  model.skin = 0.5 * r;
  model.reorder_every = 1;
  // Five spheres in touching contact along x, in reverse id order along x so
  // that re-ordering by cell really permutes them; moving sideways slowly
  // (tangential loading on the plane, no sliding at first).
  for (int i = 0; i < 5; ++i)
    model.particles.push_back(test::sphere({(4 - i) * (2 * r - 2e-6), 0, r - 4e-6}, {0, 0.002, 0}, r, {0, 0, 0.3 * i}));
  model.walls = {test::plane({0, 0, 0}, {0, 0, 1})};
  return model;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("contact history survives a list rebuild and a re-ordering", "[physics]",
                        tumble::EnabledBackends) {
  const std::pair<Accumulation, PairList> runs[] = {{Accumulation::deterministic, PairList::half},
                                                    {Accumulation::deterministic, PairList::full},
                                                    {Accumulation::atomic, PairList::half}};
  for (const auto& [mode, layout] : runs) {
    Simulation<TestType> reference(sheared_row(mode, layout));
    Simulation<TestType> disturbed(sheared_row(mode, layout));
    reference.run_steps(30);
    disturbed.run_steps(30);
    // Mid-loading: the tangential springs are loaded now.
    const HostParticles mid = disturbed.download();
    double tangential = 0;
    for (int i = 0; i < mid.n; ++i) tangential += std::fabs(mid.force[3 * i + 1]);
    REQUIRE(tangential > 0);
    disturbed.rebuild_now(true);
    disturbed.rebuild_now(true);
    reference.run_steps(30);
    disturbed.run_steps(30);
    const HostParticles a = reference.download(), b = disturbed.download();
    for (int i = 0; i < a.n; ++i) {
      int j = 0;
      while (b.id[j] != a.id[i]) ++j;
      for (int k = 0; k < 3; ++k) {
        INFO("id " << a.id[i] << " component " << k << " atomic " << (mode == Accumulation::atomic) << " half "
                   << (layout == PairList::half));
        CHECK(b.force[3 * j + k] == Approx(a.force[3 * i + k]).margin(1e-12));
        CHECK(b.x[3 * j + k] == Approx(a.x[3 * i + k]).margin(1e-15));
      }
    }
  }
}

namespace {

// A saved list as (row id, partner id) -> history, both ways round (a half
// list's entry also under its mirror, negated), so two layouts compare.
template <class Space>
std::map<std::array<std::int64_t, 2>, std::array<double, 3>> saved_pairs(const Simulation<Space>& sim, bool half) {
  const SimulationCheckpoint c = sim.checkpoint();
  const auto& id = c.arrays.int64s.at("id").values;
  const auto& off = c.arrays.int32s.at("list_offsets").values;
  const auto& part = c.arrays.int32s.at("list_partners").values;
  const auto& hist = c.arrays.reals.at("list_history").values;
  std::map<std::array<std::int64_t, 2>, std::array<double, 3>> pairs;
  for (int i = 0; i < c.n; ++i)
    for (int e = off[i]; e < off[i + 1]; ++e) {
      pairs[{id[i], id[part[e]]}] = {hist[3 * e], hist[3 * e + 1], hist[3 * e + 2]};
      if (half) pairs[{id[part[e]], id[i]}] = {-hist[3 * e], -hist[3 * e + 1], -hist[3 * e + 2]};
    }
  return pairs;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("a checkpoint resumes in the other list layout with the same histories", "[physics]",
                        tumble::EnabledBackends) {
  // docs/physics.md section 9: a full list saved and resumed as half keeps
  // each row's higher partners; a half list resumed as full gains the
  // mirrored entries with negated history. Full -> half -> full must give
  // back the same pairs and histories bit for bit, and a run resumed in the
  // other layout must go on as the uninterrupted one (to rounding: the two
  // layouts sum in different orders).
  for (const PairList first : {PairList::full, PairList::half}) {
    const PairList other = first == PairList::full ? PairList::half : PairList::full;
    INFO("saved as " << (first == PairList::full ? "full" : "half"));
    Simulation<TestType> reference(sheared_row(Accumulation::deterministic, first));
    reference.run_steps(30);
    REQUIRE(reference.neighbour_entries() > 0);
    Simulation<TestType> resumed(sheared_row(Accumulation::deterministic, other));
    resumed.restore(reference.checkpoint());
    Simulation<TestType> back(sheared_row(Accumulation::deterministic, first));
    back.restore(resumed.checkpoint());
    const auto expected = saved_pairs(reference, first == PairList::half);
    bool loaded = false;
    for (const auto& [pair, h] : expected) loaded = loaded || h[0] != 0.0 || h[1] != 0.0 || h[2] != 0.0;
    REQUIRE(loaded);  // the histories are loaded, or the comparison checks zeros
    CHECK(saved_pairs(resumed, other == PairList::half) == expected);
    CHECK(saved_pairs(back, first == PairList::half) == expected);
    reference.run_steps(30);
    resumed.run_steps(30);
    const HostParticles a = reference.download(), b = resumed.download();
    // In a mixed-precision build each half-list entry's share is rounded to
    // float before the gather adds them, so the layouts' totals differ by
    // roundings of the contact forces, not of the (much smaller) totals.
    double scale = 0.0;
    for (double f : a.force) scale = std::max(scale, std::fabs(f));
    const double margin = std::max(1e-12, test::state_tolerance(0.0, 16.0) * scale);
    for (int i = 0; i < a.n; ++i) {
      int j = 0;
      while (b.id[j] != a.id[i]) ++j;
      for (int k = 0; k < 3; ++k) {
        INFO("id " << a.id[i] << " component " << k);
        CHECK(b.force[3 * j + k] == Approx(a.force[3 * i + k]).margin(margin));
        CHECK(b.x[3 * j + k] == Approx(a.x[3 * i + k]).margin(1e-15));
      }
    }
  }
}

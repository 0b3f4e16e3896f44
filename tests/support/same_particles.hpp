// tests/support/same_particles: the particles of two runs, bitwise (the
// tests that promise an exact change: the same steps, ids, positions,
// velocities, spins, forces and torques).
#pragma once
#include <catch2/catch.hpp>

#include "integration/simulation.hpp"

namespace tumble::test {

template <class Space>
void require_same_particles(const Simulation<Space>& a, const Simulation<Space>& b) {
  REQUIRE(a.step_count() == b.step_count());
  const HostParticles x = a.download(), y = b.download();
  REQUIRE(x.id == y.id);
  CHECK(x.x == y.x);
  CHECK(x.v == y.v);
  CHECK(x.w == y.w);
  CHECK(x.force == y.force);
  CHECK(x.torque == y.torque);
}

}  // namespace tumble::test

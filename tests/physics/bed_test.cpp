// A bed of 1500 particles (4 mm, +-5 %, soft glass of the study) poured into
// a 40 mm square box comes to rest: kinetic energy small, solid fraction of
// the interior in the random-packing range 0.55..0.66 (random loose to
// random close packing of frictional spheres; Onoda & Liniger 1990, Scott &
// Kilgour 1969), and overlaps small: max below 5 % of the diameter. The
// bottom contacts carry the weight of a particle column (about 30 particles
// here): Hertz, F = (4/3) Y* sqrt(R*) delta^1.5, gives delta ~ 1.3 % of d at
// the mean force for this softened modulus; force chains carry up to ~4x the
// mean (exponential tail, Mueth, Jaeger & Nagel 1998), i.e. 4^(2/3) = 2.5x
// the overlap: about 3.3 %. Measured (2026-12-12): solid fraction 0.622,
// max overlap 3.26 % of d, identical on OpenMP and Serial.
#include <catch2/catch.hpp>
#include <iostream>

#include "integration/simulation.hpp"
#include "support/bed.hpp"
#include "tumble/backend_list.hpp"

using namespace tumble;

TEMPLATE_LIST_TEST_CASE("a poured bed comes to rest with a plausible packing and small overlaps", "[physics]",
                        tumble::EnabledBackends) {
  const double d = 0.004;
  auto bed = test::poured_box(1500, d, 0.040, 7, Accumulation::deterministic);
  Simulation<TestType> sim(bed.model);
  sim.run_steps(30000);  // 0.6 s
  const double mean_energy = sim.kinetic_energy() / sim.particle_count();
  const HostParticles h = sim.download();
  // Interior region: one diameter from the side walls and the floor, below
  // the free surface minus two diameters.
  double top = 0;
  for (int i = 0; i < h.n; ++i) top = std::max(top, h.x[3 * i + 2]);
  const double lo = -0.5 * bed.width + d, hi = 0.5 * bed.width - d, z0 = d, z1 = top - 2 * d;
  REQUIRE(z1 > z0 + 5 * d);
  // Volume of the spheres inside the region, by sampling each sphere on a
  // fine lattice (exact for spheres wholly inside, accurate at the cuts).
  double solid = 0;
  const int k = 10;
  for (int i = 0; i < h.n; ++i) {
    const double r = h.radius[i];
    const double cx = h.x[3 * i], cy = h.x[3 * i + 1], cz = h.x[3 * i + 2];
    if (cx + r < lo || cx - r > hi || cy + r < lo || cy - r > hi || cz + r < z0 || cz - r > z1) continue;
    const double cell = 2 * r / k;
    for (int a = 0; a < k; ++a)
      for (int b = 0; b < k; ++b)
        for (int c = 0; c < k; ++c) {
          const double x = cx - r + (a + 0.5) * cell, y = cy - r + (b + 0.5) * cell, z = cz - r + (c + 0.5) * cell;
          if ((x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz) > r * r) continue;
          if (x < lo || x > hi || y < lo || y > hi || z < z0 || z > z1) continue;
          solid += cell * cell * cell;
        }
  }
  const double fraction = solid / ((hi - lo) * (hi - lo) * (z1 - z0));
  const double max_overlap = sim.max_overlap();
  std::cout << "poured bed: solid fraction " << fraction << ", max overlap " << max_overlap / d * 100
            << " % of d, mean kinetic energy " << mean_energy << " J per particle\n";
  CHECK(mean_energy < 1e-8);
  CHECK(fraction > 0.55);
  CHECK(fraction < 0.66);
  CHECK(max_overlap < 0.05 * d);
}

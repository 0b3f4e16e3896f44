// benchmarks/bench_bed: particle-steps per second of a settled bed in a box
// (plane walls), the engine's figure of merit (SPEC.md section 6), for both
// force accumulations, plus memory per particle and the split of force time
// between particle-particle and wall contacts. Prints figures; asserts nothing.
//
//   bench_bed [--particles N] [--steps S] [--settle S] [--backend NAME] [--touch-bits 0|1]
//             [--candidate-slots N]
//
// --touch-bits 0 turns the list's touch bits off (Simulation::set_touch_bits;
// the same run, for comparing speeds). --candidate-slots N keeps at most N
// candidates a row in the list build's one-pass search, 0 the two-pass
// search (Simulation::set_candidate_slot_limit; the same run too).
#include <Kokkos_Core.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>

#include "core/backend.hpp"
#include "integration/simulation.hpp"
#include "laws/restitution.hpp"

using namespace tumble;

namespace {

struct Options {
  int particles = 100000;
  long steps = 2000;
  long settle = 4000;
  std::string backend = default_backend();
  bool touch_bits = true;
  int candidate_slots = -1;  // -1: the engine's default
};

Model box_bed(int count, Accumulation mode) {
  const double d = 0.004;
  const laws::Material glass{2500.0, 2.16e6, 0.3};  // the study's softened glass (SPEC.md section 3)
  Model m;
  m.accumulation = mode;
  m.particle_materials = {glass};
  m.wall_materials = {glass};
  const double c = laws::damping_from_restitution(0.9);
  m.particle_particle = {0.3, 0.01, c, c};
  m.particle_wall = m.particle_particle;
  m.dt = 2e-5;
  m.skin = 0.1 * d;
  // A body-centred cubic packing with nearest neighbours 1.03 d apart
  // (solid fraction 0.68 / 1.03^3 = 0.62, 8 neighbours): close to a settled
  // random bed (0.6, 6 to 9 list entries per particle) without minutes of
  // pouring. Square box holding about 40 cubic cells in height.
  const double a = 1.03 * d * 2.0 / std::sqrt(3.0);
  const int per_row = std::max(3, static_cast<int>(std::sqrt(count / 2.0 / 40.0)));
  // Room for the body-centred particles of the last column too.
  const double width = (per_row + 0.5) * a + 1.2 * d;
  const double h = 0.5 * width;
  auto plane = [](Vec3 p, Vec3 n) {
    WallInput w;
    w.spec.kind = WallKind::plane;
    w.spec.point = p;
    w.spec.normal = n;
    w.name = "plane";
    return w;
  };
  m.walls = {plane({0, 0, 0}, {0, 0, 1}), plane({-h, 0, 0}, {1, 0, 0}), plane({h, 0, 0}, {-1, 0, 0}),
             plane({0, -h, 0}, {0, 1, 0}), plane({0, h, 0}, {0, -1, 0})};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.005 * d, 0.005 * d);
  for (int i = 0; i < count; ++i) {
    const int site = i / 2, corner = i % 2;
    const int ix = site % per_row, iy = (site / per_row) % per_row, iz = site / (per_row * per_row);
    const double shift = corner ? 0.5 * a : 0.0;
    ParticleSpec p;
    p.x = {-h + 0.6 * d + ix * a + shift + jitter(rng), -h + 0.6 * d + iy * a + shift + jitter(rng),
           0.51 * d + iz * a + shift};
    p.radius = 0.5 * d * (1.0 + jitter(rng) / d);
    m.particles.push_back(p);
  }
  return m;
}

struct Bench {
  const Options& o;
  template <class Space>
  int operator()() const {
    for (auto mode : {Accumulation::deterministic, Accumulation::atomic}) {
      Simulation<Space> sim(box_bed(o.particles, mode));
      sim.set_touch_bits(o.touch_bits);
      if (o.candidate_slots >= 0) sim.set_candidate_slot_limit(o.candidate_slots);
      sim.run_steps(o.settle);
      Kokkos::fence();
      const long builds0 = sim.counters().list_builds;
      Kokkos::Timer timer;
      sim.run_steps(o.steps);
      Kokkos::fence();
      const double seconds = timer.seconds();
      const double rate = double(o.particles) * o.steps / seconds;
      const long builds = sim.counters().list_builds - builds0;
      const auto split = sim.profile_forces(20);
      std::printf("backend %-7s mode %-13s particles %d steps %ld: %.3f s, %.4g particle-steps/s, "
                  "%ld list builds (%.1f entries/particle), %.0f bytes/particle, mean KE %.3g J; force time per step: pairs %.3g ms, "
                  "walls %.3g ms, one list build %.3g ms\n",
                  backend_name<Space>(), mode == Accumulation::atomic ? "atomic" : "deterministic", o.particles, o.steps,
                  seconds, rate, builds, double(sim.neighbour_entries()) / o.particles,
                  double(sim.device_bytes()) / o.particles,
                  sim.kinetic_energy() / o.particles, split.pair_seconds * 1e3, split.wall_seconds * 1e3, split.build_seconds * 1e3);
    }
    return 0;
  }
};

}  // namespace

int main(int argc, char** argv) {
  Kokkos::ScopeGuard guard(argc, argv);
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--particles") o.particles = std::atoi(argv[i + 1]);
    else if (key == "--steps") o.steps = std::atol(argv[i + 1]);
    else if (key == "--settle") o.settle = std::atol(argv[i + 1]);
    else if (key == "--backend") o.backend = argv[i + 1];
    else if (key == "--touch-bits") {
      if (std::strcmp(argv[i + 1], "0") != 0 && std::strcmp(argv[i + 1], "1") != 0) {
        std::fprintf(stderr, "bench_bed: --touch-bits %s: expected 0 or 1\n", argv[i + 1]);
        return 2;
      }
      o.touch_bits = argv[i + 1][0] == '1';
    }
    else if (key == "--candidate-slots") {
      char* end = nullptr;
      const long slots = std::strtol(argv[i + 1], &end, 10);
      if (end == argv[i + 1] || *end != '\0' || slots < 0 || slots > 1024) {
        std::fprintf(stderr, "bench_bed: --candidate-slots %s: expected a whole number from 0 to 1024\n", argv[i + 1]);
        return 2;
      }
      o.candidate_slots = static_cast<int>(slots);
    }
    else if (key.rfind("--kokkos", 0) == 0) --i;
    else {
      std::fprintf(stderr, "bench_bed: unknown option %s\n", key.c_str());
      return 2;
    }
  }
  return with_backend(o.backend, Bench{o});
}

// benchmarks/bench_blender: the figure of merit of SPEC.md section 6 on the
// study's case: particle-steps per second of the tote blender WITH the baffle,
// history and rolling friction on, after settling, wall contacts and list
// rebuilds included, no output; plus memory per particle and the cost of the
// wall contacts relative to the particle-particle contacts. Prints figures;
// asserts nothing.
//
//   bench_blender [--case FILE] [--count N] [--settle SECONDS] [--revolutions R] [--backend NAME]
#include "tumble/source_paths.hpp"
#include <Kokkos_Core.hpp>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "app/blender_setup.hpp"
#include "config/case_file.hpp"
#include "core/backend.hpp"
#include "integration/simulation.hpp"

using namespace tumble;

namespace {

struct Options {
  std::string case_path = std::string(TUMBLE_SOURCE_DIR) + "/cases/tote_baffle.toml";
  long count = 0;  // 0: the case's fill
  double settle = 0.6;
  double revolutions = 0.05;
  std::string backend = default_backend();
  std::string accumulation;  // empty: the case's
};

struct Bench {
  const Options& o;
  template <class Space>
  int operator()() const {
    std::vector<std::string> overrides = {"grid.cache_dir=.tumble-cache"};
    if (o.count > 0) overrides.push_back("fill.count=" + std::to_string(o.count));
    if (!o.accumulation.empty()) overrides.push_back("simulation.accumulation=\"" + o.accumulation + "\"");
    config::CaseConfig c = config::read_case(o.case_path, overrides);
    if (o.count > 0) c.blender->fill_fraction.reset();
    std::vector<std::string> log;
    Kokkos::Timer setup;
    app::BlenderWorld world = app::make_blender_world(c, log);
    Simulation<Space> sim(world.model);
    const double setup_s = setup.seconds();
    sim.run_steps(static_cast<long>(o.settle / sim.dt()));
    RotationSchedule r = world.model.rotation;
    r.enabled = true;
    r.start_time = sim.time();
    r.ramp_time = 0.0;  // full speed at once: the figure is for the rotating bed
    sim.set_rotation(r);
    const long steps = static_cast<long>(o.revolutions * world.revolution_time / sim.dt());
    sim.run_steps(std::min(steps / 10 + 1, 500L));
    Kokkos::fence();
    const long builds0 = sim.counters().list_builds;
    Kokkos::Timer timer;
    sim.run_steps(steps);
    Kokkos::fence();
    const double seconds = timer.seconds();
    const long builds = sim.counters().list_builds - builds0;
    const auto split = sim.profile_forces(20);
    const int n = sim.particle_count();
    std::printf("backend %s, case %s, %s accumulation, %d particles, dt %.3g s, %ld steps (%.3g rev at %.3g rpm): "
                "%.3f s, %.4g particle-steps/s; %ld list builds (%.1f entries/particle); device memory %.0f bytes/particle "
                "(+ grids %.1f MiB); force time per step: pairs %.3g ms, walls %.3g ms (walls/pairs %.2f), one list build %.3g ms; set-up %.1f s\n",
                backend_name<Space>(), o.case_path.c_str(),
                c.accumulation == Accumulation::atomic ? "atomic" : "deterministic", n, sim.dt(), steps,
                o.revolutions, c.blender->rpm, seconds, double(n) * steps / seconds, builds, double(sim.neighbour_entries()) / n,
                double(sim.device_bytes() - world.grid_bytes) / n, world.grid_bytes / 1048576.0,
                split.pair_seconds * 1e3, split.wall_seconds * 1e3, split.wall_seconds / split.pair_seconds,
                split.build_seconds * 1e3, setup_s);
    return 0;
  }
};

}  // namespace

int main(int argc, char** argv) {
  Kokkos::ScopeGuard guard(argc, argv);
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string key = argv[i];
    if (key.rfind("--kokkos", 0) == 0) continue;
    if (i + 1 >= argc) {
      std::fprintf(stderr, "bench_blender: %s needs a value\n", key.c_str());
      return 2;
    }
    const std::string value = argv[++i];
    if (key == "--case") o.case_path = value;
    else if (key == "--count") o.count = std::atol(value.c_str());
    else if (key == "--settle") o.settle = std::atof(value.c_str());
    else if (key == "--revolutions") o.revolutions = std::atof(value.c_str());
    else if (key == "--backend") o.backend = value;
    else if (key == "--accumulation") o.accumulation = value;
    else {
      std::fprintf(stderr, "bench_blender: unknown option %s\n", key.c_str());
      return 2;
    }
  }
  try {
    return with_backend(o.backend, Bench{o});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_blender: %s\n", e.what());
    return 1;
  }
}

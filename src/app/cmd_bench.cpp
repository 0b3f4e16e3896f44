// app/cmd_bench: `tumble bench [CASE]`, the benchmark suite comparing
// backends (SPEC.md section 6). For each size (--diameter or --particles) it
// builds the blender case once, settles the bed once on the first backend
// with the vessel at rest, then, on every backend asked for, restores that
// settled bed, starts the rotation at full speed and times a stretch of
// steps without output: first unfenced (the figure of merit), then a
// shorter stretch with every phase fenced and timed (the split). Prints one
// table; --json FILE writes the same rows.
//
// The floor: a step must at least read and write every particle's state
// once and read and write every list entry's history and partner once, and
// over a deterministic half list write each entry's results once and read
// them twice (bytes_per_step below); divided by the device's copy bandwidth, measured
// here by a device-to-device copy, that gives the fastest possible step.
// The fraction of the floor is that time over the measured step time.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/blender_setup.hpp"
#include "app/cli_checks.hpp"
#include "app/commands.hpp"
#include "config/case_file.hpp"
#include "core/error.hpp"
#include "core/precision.hpp"
#include "integration/device_info.hpp"
#include "integration/engine.hpp"
#include "io/atomic_file.hpp"

namespace tumble::app {
namespace {

struct BenchOptions {
  std::string case_path = "cases/tote_baffle.toml";
  std::vector<std::string> backends;       // empty: every enabled backend
  std::vector<double> diameters;           // m; empty: the case's
  std::vector<long> particles;             // fill.count; empty: the case's fill
  std::vector<std::string> overrides;      // --set
  double settle = 0.4;                     // s of settling before the rotation starts
  long steps = 2000;                       // timed steps (unfenced)
  long phase_steps = 200;                  // fenced, phase-timed steps
  std::string json_path;
} bench_options;

// One size of the case: its overrides and a label.
struct Size {
  std::vector<std::string> overrides;
  std::string label;
};

struct Row {
  std::string backend, device, size, list;
  int particles = 0;
  long steps = 0;
  double seconds = 0, rate = 0, ns_per_particle_step = 0;
  double build_us = 0, contacts_us = 0, walls_us = 0, pairs_us = 0, integration_us = 0, host_wait_us = 0,
         health_us = 0;
  double builds_per_step = 0, entries_per_particle = 0, bytes_per_particle = 0, grid_mib = 0;
  int walls = 0;
  double walls_per_particle = 0;  // walls the contact kernels evaluate per particle (walls/wall_candidates.hpp)
  double copy_bandwidth = 0, floor_bytes = 0, floor_fraction = 0;
};

std::vector<Size> sizes_of(const BenchOptions& o) {
  std::vector<Size> sizes;
  for (double d : o.diameters) {
    std::ostringstream s;
    s << "fill.diameter=" << d;
    sizes.push_back({{s.str()}, "d " + std::to_string(d * 1e3).substr(0, 5) + " mm"});
  }
  for (long n : o.particles) sizes.push_back({{"fill.count=" + std::to_string(n)}, std::to_string(n) + " particles"});
  if (sizes.empty()) sizes.push_back({{}, "case"});
  return sizes;
}

// The minimal traffic of one step (see the file comment): the particle
// state read and written once, the list's partners read and its history
// read and written once.
double bytes_per_step(const Engine& e, bool gathered) {
  const double n = e.particle_count(), entries = e.neighbour_entries();
  // Position, velocity and spin records in double; the load record, torque,
  // 1/I, the histories and the results in the state's precision
  // (core/precision.hpp).
  const double real = sizeof(StateReal);
  const double state = 8.0 * (4 + 4 + 4) + real * (4 + 3 + 1) + 4 + 8;  // records, torque, 1/I, species, id
  return 2.0 * n * state + entries * (4.0 + 2.0 * 3 * real + (gathered ? 3.0 * 8 * real + 4.0 : 0.0));
}

Row time_backend(const std::string& backend, const BlenderWorld& world, const SimulationCheckpoint& settled,
                 const BenchOptions& o, const std::string& size) {
  const std::unique_ptr<Engine> e = make_engine(backend, world.model);
  e->restore(settled);
  RotationSchedule r = world.model.rotation;
  r.enabled = true;
  r.start_time = e->time();
  r.ramp_time = 0.0;  // full speed at once: the figure is for the rotating bed
  e->set_rotation(r);
  e->run_steps(std::max(1L, o.steps / 10));  // the bed starts to move; caches and pools warm up
  e->kinetic_energy();                        // waits for the device
  const long builds0 = e->counters().list_builds;
  const auto start = std::chrono::steady_clock::now();
  e->run_steps(o.steps);
  e->kinetic_energy();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const long builds = e->counters().list_builds - builds0;

  e->time_phases(true);
  e->run_steps(o.phase_steps);
  e->time_phases(false);
  const PhaseTimes t = e->phase_times();
  const ForceProfile split = e->profile_forces(10);

  Row row;
  row.backend = backend;
  row.device = device_description(backend);
  row.size = size;
  row.list = e->half_list() ? "half" : "full";
  row.particles = e->particle_count();
  row.steps = o.steps;
  row.seconds = seconds;
  row.rate = seconds > 0 ? double(row.particles) * o.steps / seconds : 0.0;
  row.ns_per_particle_step = row.rate > 0 ? 1e9 / row.rate : 0.0;
  const double per_step = t.steps > 0 ? 1e6 / t.steps : 0.0;
  row.build_us = t.list_build * per_step;
  row.contacts_us = t.contacts * per_step;
  row.integration_us = t.integration * per_step;
  row.host_wait_us = t.host_wait * per_step;
  row.health_us = t.health * per_step;
  row.pairs_us = split.pair_seconds * 1e6;
  row.walls_us = split.wall_seconds * 1e6;
  row.builds_per_step = o.steps > 0 ? double(builds) / o.steps : 0.0;
  row.entries_per_particle = double(e->neighbour_entries()) / std::max(1, row.particles);
  row.walls = static_cast<int>(world.model.walls.size());
  row.walls_per_particle = e->wall_candidates_per_particle();
  row.bytes_per_particle = double(e->device_bytes() - e->wall_grid_bytes()) / std::max(1, row.particles);
  row.grid_mib = e->wall_grid_bytes() / 1048576.0;
  row.copy_bandwidth = copy_bandwidth(backend, std::size_t(256) << 20);
  row.floor_bytes = bytes_per_step(*e, e->half_list() && world.model.accumulation == Accumulation::deterministic);
  const double floor_seconds = row.copy_bandwidth > 0 ? row.floor_bytes / row.copy_bandwidth : 0.0;
  row.floor_fraction = seconds > 0 ? floor_seconds * o.steps / seconds : 0.0;
  return row;
}

void print_table(const std::vector<Row>& rows) {
  std::printf("precision: %s (core/precision.hpp)\n", precision_name);
  std::printf(
      "| backend | device | size | list | particles | steps | particle-steps/s | ns/particle-step | list build us/step | "
      "contacts us/step (pairs, walls alone) | integration us/step | host waits us/step | builds/step | "
      "entries/particle | walls/particle (of) | bytes/particle (+ grids MiB) | copy GB/s | fraction of floor |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows)
    std::printf("| %s | %s | %s | %s | %d | %ld | %.3g | %.3g | %.1f | %.1f (%.1f, %.1f) | %.1f | %.1f | %.3f | %.2f | "
                "%.2f (%d) | %.0f (+ %.1f) | %.0f | %.3f |\n",
                r.backend.c_str(), r.device.c_str(), r.size.c_str(), r.list.c_str(), r.particles, r.steps, r.rate,
                r.ns_per_particle_step, r.build_us, r.contacts_us, r.pairs_us, r.walls_us, r.integration_us,
                r.host_wait_us, r.builds_per_step, r.entries_per_particle, r.walls_per_particle, r.walls,
                r.bytes_per_particle, r.grid_mib,
                r.copy_bandwidth / 1e9, r.floor_fraction);
  std::fflush(stdout);
}

std::string rows_json(const std::vector<Row>& rows, const BenchOptions& o) {
  nlohmann::json out;
  out["case"] = o.case_path;
  out["precision"] = precision_name;  // the build's (core/precision.hpp)
  out["settle_seconds"] = o.settle;
  out["floor"] = "bytes per step (state read and written once, list partners read, history read and written, "
                 "a deterministic half list's results written once and read twice) "
                 "over the measured device-to-device copy bandwidth";
  for (const Row& r : rows)
    out["rows"].push_back({{"backend", r.backend},
                           {"device", r.device},
                           {"size", r.size},
                           {"list", r.list},
                           {"particles", r.particles},
                           {"steps", r.steps},
                           {"seconds", r.seconds},
                           {"particle_steps_per_second", r.rate},
                           {"ns_per_particle_step", r.ns_per_particle_step},
                           {"list_build_us_per_step", r.build_us},
                           {"contacts_us_per_step", r.contacts_us},
                           {"pairs_alone_us", r.pairs_us},
                           {"walls_alone_us", r.walls_us},
                           {"integration_us_per_step", r.integration_us},
                           {"host_wait_us_per_step", r.host_wait_us},
                           {"health_us_per_step", r.health_us},
                           {"list_builds_per_step", r.builds_per_step},
                           {"entries_per_particle", r.entries_per_particle},
                           {"walls", r.walls},
                           {"walls_per_particle", r.walls_per_particle},
                           {"device_bytes_per_particle", r.bytes_per_particle},
                           {"grid_mib", r.grid_mib},
                           {"copy_bandwidth_bytes_per_second", r.copy_bandwidth},
                           {"floor_bytes_per_step", r.floor_bytes},
                           {"fraction_of_floor", r.floor_fraction}});
  return out.dump(2) + "\n";
}

int run_bench(const BenchOptions& o, bool quiet) {
  std::vector<std::string> backends = o.backends;
  if (backends.empty()) backends = enabled_backends();
  for (const auto& b : backends) require_backend(b);
  if (o.steps < 1 || o.phase_steps < 1) throw InputError("--steps and --phase-steps must be at least 1");
  if (!(o.settle >= 0)) throw InputError("--settle must be >= 0 s");
  std::vector<Row> rows;
  for (const Size& size : sizes_of(o)) {
    std::vector<std::string> overrides = o.overrides;
    overrides.insert(overrides.end(), size.overrides.begin(), size.overrides.end());
    config::CaseConfig c = config::read_case(o.case_path, overrides);
    if (!c.blender) throw InputError(o.case_path + ": tumble bench needs a blender case");
    if (c.blender->count) c.blender->fill_fraction.reset();
    std::vector<std::string> log;
    const BlenderWorld world = make_blender_world(c, log);
    if (!quiet)
      std::cerr << "tumble bench: " << size.label << ": " << world.model.particles.size() << " particles, settling "
                << o.settle << " s on " << backends.front() << "\n";
    SimulationCheckpoint settled;
    {
      const std::unique_ptr<Engine> e = make_engine(backends.front(), world.model);
      e->run_steps(static_cast<long>(std::ceil(o.settle / e->dt())));
      settled = e->checkpoint();
    }
    for (const auto& b : backends) {
      rows.push_back(time_backend(b, world, settled, o, size.label));
      if (!quiet) std::cerr << "tumble bench: " << b << ": " << rows.back().rate << " particle-steps/s\n";
    }
  }
  print_table(rows);
  if (!o.json_path.empty()) io::write_file_atomically(o.json_path, rows_json(rows, o));
  return 0;
}

}  // namespace

Command register_bench(CLI::App& app) {
  auto* cmd = app.add_subcommand("bench", "time a blender case on every enabled backend (or those given)");
  auto& o = bench_options;
  cmd->add_option("case", o.case_path, "blender case (default cases/tote_baffle.toml, the study's)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--backend", o.backends, "backends to time (default: every enabled one), e.g. --backend cuda,openmp")
      ->delimiter(',');
  cmd->add_option("--diameter", o.diameters, "bead diameters to time, m (comma-separated)")
      ->delimiter(',')
      ->check(positive_number());
  cmd->add_option("--particles", o.particles, "particle counts to time (comma-separated)")
      ->delimiter(',')
      ->check(positive_number());
  cmd->add_option("--set", o.overrides, "override a case value, e.g. --set simulation.accumulation=\"atomic\"");
  cmd->add_option("--settle", o.settle, "seconds of settling before the rotation starts (default 0.4)");
  cmd->add_option("--steps", o.steps, "timed steps per backend (default 2000)");
  cmd->add_option("--phase-steps", o.phase_steps, "fenced steps for the time split (default 200)");
  cmd->add_option("--json", o.json_path, "also write the table as JSON to this file");
  return {cmd, [](const CommonOptions& common) { return run_bench(bench_options, common.quiet); }};
}

}  // namespace tumble::app

// app/explicit_run: the time loop of an explicit case (see the header). The
// trajectory is written every trajectory_interval (rounded to whole steps);
// rows and the final state are looked up by particle id, since re-ordering
// permutes the arrays.
#include "app/explicit_run.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

#include "app/interrupt.hpp"
#include "app/progress.hpp"
#include "core/error.hpp"
#include "io/csv_writer.hpp"

namespace tumble::app {
namespace {

void write_trajectory_rows(const Engine& engine, const config::CaseConfig& c, io::CsvWriter& trajectory) {
  if (c.trajectory_ids.empty()) return;
  const HostParticles h = engine.download();
  for (long long want : c.trajectory_ids)
    for (int i = 0; i < h.n; ++i)
      if (h.id[i] == want) {
        std::vector<double> row = {engine.time(), double(want)};
        for (const auto* a : {&h.x, &h.v, &h.w, &h.force, &h.torque})
          for (int k = 0; k < 3; ++k) row.push_back((*a)[3 * i + k]);
        trajectory.write_row(row);
      }
}

void write_final_state(const Engine& engine, const RunPaths& paths) {
  const HostParticles h = engine.download();
  io::CsvWriter final_state(paths.dir + "/final_state.csv", {"time", "id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy",
                                                             "wz", "radius", "material", "species"});
  std::vector<int> order(h.n);
  for (int i = 0; i < h.n; ++i) order[h.id[i]] = i;
  for (int i : order) {
    std::vector<double> row = {engine.time(), double(h.id[i])};
    for (const auto* a : {&h.x, &h.v, &h.w})
      for (int k = 0; k < 3; ++k) row.push_back((*a)[3 * i + k]);
    row.push_back(h.radius[i]);
    row.push_back(h.material[i]);
    row.push_back(h.species[i]);
    final_state.write_row(row);
  }
  final_state.finish();
}

}  // namespace

int run_explicit(Engine& engine, const RunOptions& o, const config::CaseConfig& c, const RunPaths& paths) {
  const double dt = engine.dt();
  io::CsvWriter trajectory(paths.dir + "/trajectory.csv",
                           {"time", "id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "fx", "fy", "fz", "tx", "ty",
                            "tz"});  // columns: docs/output-files.md, "trajectory.csv"
  const long total = static_cast<long>(std::ceil(c.duration / dt - 1e-9));
  const long every = c.trajectory_interval > 0 ? std::max(1L, std::lround(c.trajectory_interval / dt)) : 1;
  InterruptGuard guard;
  Progress progress(double(total), "steps");
  write_trajectory_rows(engine, c, trajectory);
  for (long done = 0; done < total;) {
    const long chunk = std::min(every, total - done);
    engine.run_steps(chunk);
    done += chunk;
    write_trajectory_rows(engine, c, trajectory);
    if (!o.quiet) progress.update(double(done), engine.backend());
    if (interrupted()) {
      trajectory.finish();
      write_final_state(engine, paths);
      throw RunAborted("interrupted at t = " + format_number("%.6g", engine.time()) +
                       " s; trajectory and final_state.csv written up to there");
    }
  }
  progress.finish();
  engine.check_health();
  trajectory.finish();
  if (c.write_final_state) write_final_state(engine, paths);
  std::cout << "tumble: " << total << " steps of " << dt << " s on " << engine.backend() << "; results in "
            << paths.dir << "/ (trajectory.csv" << (c.write_final_state ? ", final_state.csv" : "") << ")\n";
  return 0;
}

}  // namespace tumble::app

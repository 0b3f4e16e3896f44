// app/explicit_run: the time loop of an explicit case (see the header). The
// trajectory is written every trajectory_interval (rounded to whole steps);
// rows and the final state are looked up by particle id, since re-ordering
// permutes the arrays.
#include "app/explicit_run.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/interrupt.hpp"
#include "app/progress.hpp"
#include "core/error.hpp"
#include "io/csv_writer.hpp"

namespace tumble::app {
namespace {

// Rows at the engine's current time: one per trajectory particle (with the
// largest overlap and the number of its contacts), and, when asked for,
// every contact (contacts.csv). Both from the same force evaluation.
void write_rows(const Engine& engine, const config::CaseConfig& c, io::CsvWriter& trajectory,
                io::CsvWriter* contacts) {
  if (c.trajectory_ids.empty() && contacts == nullptr) return;
  const std::vector<ContactRecord> touching = engine.contacts();
  if (contacts != nullptr)
    for (const ContactRecord& r : touching) {
      std::vector<double> row = {engine.time(), double(r.a), double(r.b), double(r.wall), r.overlap, r.normal_force};
      row.insert(row.end(), r.tangential.begin(), r.tangential.end());
      row.insert(row.end(), r.normal.begin(), r.normal.end());
      contacts->write_row(row);
    }
  if (c.trajectory_ids.empty()) return;
  const HostParticles h = engine.download();
  for (long long want : c.trajectory_ids)
    for (int i = 0; i < h.n; ++i)
      if (h.id[i] == want) {
        std::vector<double> row = {engine.time(), double(want)};
        for (const auto* a : {&h.x, &h.v, &h.w, &h.force, &h.torque})
          for (int k = 0; k < 3; ++k) row.push_back((*a)[3 * i + k]);
        double deepest = 0.0;
        int count = 0;
        for (const ContactRecord& r : touching)
          if (r.a == want || r.b == want) {
            deepest = std::max(deepest, r.overlap);
            ++count;
          }
        row.push_back(deepest);
        row.push_back(count);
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
  // Columns: docs/output-files.md, "trajectory.csv" and "contacts.csv".
  io::CsvWriter trajectory(paths.dir + "/trajectory.csv",
                           {"time", "id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "fx", "fy", "fz", "tx", "ty",
                            "tz", "overlap", "contacts"});
  std::unique_ptr<io::CsvWriter> contacts;
  if (c.write_contacts)
    contacts = std::make_unique<io::CsvWriter>(
        paths.dir + "/contacts.csv", std::vector<std::string>{"time", "a", "b", "wall", "overlap", "fn", "ftx", "fty",
                                                              "ftz", "nx", "ny", "nz"});
  auto finish_tables = [&] {
    trajectory.finish();
    if (contacts) contacts->finish();
  };
  const long total = static_cast<long>(std::ceil(c.duration / dt - 1e-9));
  const long every = c.trajectory_interval > 0 ? std::max(1L, std::lround(c.trajectory_interval / dt)) : 1;
  InterruptGuard guard;
  Progress progress(double(total), "steps");
  write_rows(engine, c, trajectory, contacts.get());
  for (long done = 0; done < total;) {
    const long chunk = std::min(every, total - done);
    engine.run_steps(chunk);
    done += chunk;
    write_rows(engine, c, trajectory, contacts.get());
    if (!o.quiet) progress.update(double(done), engine.backend());
    if (interrupted()) {
      finish_tables();
      write_final_state(engine, paths);
      throw RunAborted("interrupted at t = " + format_number("%.6g", engine.time()) +
                       " s; trajectory" + std::string(contacts ? ", contacts" : "") +
                       " and final_state.csv written up to there");
    }
  }
  progress.finish();
  engine.check_health();
  finish_tables();
  if (c.write_final_state) write_final_state(engine, paths);
  std::cout << "tumble: " << total << " steps of " << dt << " s on " << engine.backend() << "; results in "
            << paths.dir << "/ (trajectory.csv" << (contacts ? ", contacts.csv" : "")
            << (c.write_final_state ? ", final_state.csv" : "") << ")\n";
  return 0;
}

}  // namespace tumble::app

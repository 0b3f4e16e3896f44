// app/cmd_run: `tumble run CASE`. Explicit cases (particles and planes listed
// in the file) run for simulation.duration and write trajectories; blender
// cases fill, settle, colour, rotate, analyse and write the study's outputs.
// The time loop is templated on the backend; everything else is host code.
#include <Kokkos_Core.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "analysis/mixing_rate.hpp"
#include "analysis/pattern_picture.hpp"
#include "analysis/plots.hpp"
#include "analysis/time_series.hpp"
#include "app/blender_setup.hpp"
#include "app/checkpoint_file.hpp"
#include "app/commands.hpp"
#include "app/progress.hpp"
#include "app/run_directory.hpp"
#include "app/run_options.hpp"
#include "config/case_file.hpp"
#include "config/model_builder.hpp"
#include "core/backend.hpp"
#include "integration/simulation.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"
#include "io/snapshots.hpp"

namespace tumble::app {
namespace {

std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) { interrupted = true; }

struct InterruptGuard {
  void (*previous)(int);
  InterruptGuard() { previous = std::signal(SIGINT, on_interrupt); }
  ~InterruptGuard() { std::signal(SIGINT, previous); }
};

std::string fmt(const char* f, double a) {
  char text[64];
  std::snprintf(text, sizeof text, f, a);
  return text;
}

// ----------------------------------------------------------------- explicit
template <class Space>
int run_explicit(const RunOptions& o, const config::CaseConfig& c, const Model& model, const RunPaths& paths) {
  Simulation<Space> sim(model);
  std::vector<std::string> columns = {"time", "id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "fx", "fy", "fz"};
  io::CsvWriter trajectory(paths.dir + "/trajectory.csv", columns);
  const long total = static_cast<long>(std::ceil(c.duration / model.dt - 1e-9));
  const long every = c.trajectory_interval > 0 ? std::max(1L, std::lround(c.trajectory_interval / model.dt)) : 1;
  auto write_rows = [&] {
    if (c.trajectory_ids.empty()) return;
    const HostParticles h = sim.download();
    for (long long want : c.trajectory_ids)
      for (int i = 0; i < h.n; ++i)
        if (h.id[i] == want) {
          std::vector<double> row = {sim.time(), double(want)};
          for (const auto* a : {&h.x, &h.v, &h.w, &h.force})
            for (int k = 0; k < 3; ++k) row.push_back((*a)[3 * i + k]);
          trajectory.write_row(row);
        }
  };
  auto write_final_state = [&] {
    const HostParticles h = sim.download();
    io::CsvWriter final_state(paths.dir + "/final_state.csv",
                              {"time", "id", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "radius", "material", "species"});
    std::vector<int> order(h.n);
    for (int i = 0; i < h.n; ++i) order[h.id[i]] = i;
    for (int i : order) {
      std::vector<double> row = {sim.time(), double(h.id[i])};
      for (const auto* a : {&h.x, &h.v, &h.w})
        for (int k = 0; k < 3; ++k) row.push_back((*a)[3 * i + k]);
      row.push_back(h.radius[i]);
      row.push_back(h.material[i]);
      row.push_back(h.species[i]);
      final_state.write_row(row);
    }
    final_state.finish();
  };
  InterruptGuard guard;
  Progress progress(double(total), "steps");
  write_rows();
  for (long done = 0; done < total;) {
    const long chunk = std::min(every, total - done);
    sim.run_steps(chunk);
    done += chunk;
    write_rows();
    if (!o.quiet) progress.update(double(done), backend_name<Space>());
    if (interrupted) {
      trajectory.finish();
      write_final_state();
      throw RunAborted("interrupted at t = " + fmt("%.6g", sim.time()) + " s; trajectory and final_state.csv written up to there");
    }
  }
  progress.finish();
  sim.check_health();
  trajectory.finish();
  if (c.write_final_state) write_final_state();
  std::cout << "tumble: " << total << " steps of " << model.dt << " s on " << backend_name<Space>() << "; results in "
            << paths.dir << "/ (trajectory.csv" << (c.write_final_state ? ", final_state.csv" : "") << ")\n";
  return 0;
}

// ------------------------------------------------------------------ blender
struct BlenderOutputs {
  const config::BlenderConfig& b;
  const BlenderWorld& world;
  const RunPaths& paths;
  std::vector<analysis::MixingSample> samples;
  io::SnapshotSeries snapshots;
};

// Event times are exact multiples of their interval in revolutions (the loop
// stops on them), so a relative tolerance only absorbs rounding.
bool is_multiple(double revolutions, double interval) {
  if (!(interval > 0)) return false;
  const double k = revolutions / interval;
  return std::fabs(k - std::round(k)) < 1e-9 * std::max(1.0, k);
}

io::SnapshotFrame make_frame(const HostParticles& h, const std::vector<std::array<double, 3>>& body, double time,
                             double revolutions, long step) {
  io::SnapshotFrame f;
  f.time = time;
  f.revolutions = revolutions;
  f.step = step;
  f.n = h.n;
  f.position = h.x;
  f.velocity = h.v;
  f.angular_velocity = h.w;
  f.radius = h.radius;
  f.species = h.species;
  f.id.assign(h.id.begin(), h.id.end());
  f.position_body.reserve(3 * body.size());
  for (const auto& p : body) f.position_body.insert(f.position_body.end(), p.begin(), p.end());
  return f;
}

void write_pictures(const std::vector<std::array<double, 3>>& body, const HostParticles& h, const BlenderWorld& w,
                    const config::BlenderConfig& b, double revolutions, const std::string& dir) {
  const Vec3 a = w.model.rotation.axis, c = w.model.rotation.centre;
  const std::array<double, 3> axis{a.x, a.y, a.z}, centre{c.x, c.y, c.z};
  const double extent = 1.25 * std::sqrt(2.0) * std::max(b.tote.bin_width, b.tote.bin_height + b.tote.hopper_height);
  for (auto kind : {analysis::SliceKind::radial, analysis::SliceKind::axial}) {
    analysis::SliceSpec s;
    s.kind = kind;
    s.half_thickness = 0.75 * b.diameter;
    s.metres_per_pixel = extent / 600.0;
    s.view_width = extent;
    s.view_height = extent;
    s.default_radius = 0.5 * b.diameter;
    char name[160];
    std::snprintf(name, sizeof name, "%s/%s_rev%06.3f.png", dir.c_str(),
                  kind == analysis::SliceKind::radial ? "radial" : "axial", revolutions);
    analysis::write_cross_section_png(body, h.species, h.radius, axis, centre, s, name);
  }
}

template <class Space>
int run_blender(const RunOptions& o, const config::CaseConfig& c, const BlenderWorld& world,
                const std::vector<std::string>& log, const RunPaths& paths) {
  const config::BlenderConfig& b = *c.blender;
  if (!o.quiet)
    for (const auto& line : log) std::cerr << "tumble: " << line << "\n";
  Simulation<Space> sim(world.model);
  RunProgress progress_state;
  progress_state.case_text = c.text;
  progress_state.backend = backend_name<Space>();
  InterruptGuard guard;

  // The last checkpoint written, named in every report of a stopped run.
  std::string last_checkpoint = "none yet";
  auto save = [&](const std::string& path) {
    write_checkpoint(path, sim.checkpoint(), progress_state);
    last_checkpoint = path + " (t = " + fmt("%.6g", sim.time()) + " s)";
  };
  // A lost particle or NaN found while stepping stops the run with the
  // last checkpoint named, so the user knows where to go back to.
  auto guarded = [&](auto&& action) {
    try {
      action();
    } catch (const RunAborted& e) {
      throw RunAborted(std::string(e.what()) + "; last checkpoint: " + last_checkpoint);
    }
  };
  auto step = [&](long n) { guarded([&] { sim.run_steps(n); }); };
  auto checked = [&] { guarded([&] { sim.check_health(); }); };
  std::vector<analysis::MixingSample> samples;

  progress_state.phase = "settling";
  if (o.resume || !o.settled_from.empty()) {
    RunProgress saved;
    const std::string from = o.resume ? paths.checkpoint() : o.settled_from;
    const SimulationCheckpoint cp = read_checkpoint(from, saved);
    sim.restore(cp);
    progress_state.phase = saved.phase;
    progress_state.rotation_start = saved.rotation_start;
    last_checkpoint = from;
    if (o.resume && file_exists(paths.mixing())) samples = analysis::read_time_series_csv(paths.mixing());
    if (!o.quiet) std::cerr << "tumble: continuing from " << from << " (t = " << sim.time() << " s, phase " << saved.phase << ")\n";
  }
  if (progress_state.phase == "settling") {
    // Settle with the vessel at rest until the bed is quiet.
    const long chunk = std::max(1L, std::lround(0.01 / sim.dt()));
    Progress settling(b.settle_time, "s settling");
    while (sim.time() < b.settle_time) {
      step(chunk);
      checked();
      const double mean_energy = sim.kinetic_energy() / sim.particle_count();
      if (!o.quiet) settling.update(sim.time(), "mean kinetic energy " + fmt("%.3g", mean_energy) + " J");
      if (mean_energy < b.settle_energy && sim.time() > 0.05) break;
      if (interrupted) {
        save(paths.checkpoint());
        throw RunAborted("interrupted while settling at t = " + fmt("%.4g", sim.time()) + " s; checkpoint " +
                         paths.checkpoint() + " written; continue with --resume");
      }
    }
    settling.finish();
    progress_state.phase = "settled";
    save(paths.settled());
  }

  if (progress_state.phase == "settled") {
    // Colour by the loading profile in the body frame (still at rest).
    const HostParticles h = sim.download();
    std::vector<std::array<double, 3>> by_id(h.n);
    const auto body = to_body_frame(h.x, Mat3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, world.model.rotation.centre);
    for (int i = 0; i < h.n; ++i) by_id[h.id[i]] = body[i];
    sim.set_species_by_id(loading_species(b.loading, by_id, world.model.rotation.axis, world.model.rotation.centre, b.seed));
    progress_state.phase = "rotating";
    progress_state.rotation_start = sim.time();
    if (!o.quiet) std::cerr << "tumble: settled at t = " << sim.time() << " s; loading '" << b.loading << "', rotating\n";
  }
  RotationSchedule rotation = world.model.rotation;
  rotation.enabled = true;
  rotation.start_time = progress_state.rotation_start;
  sim.set_rotation(rotation);

  auto revolutions = [&] { return rotation.angle_at(sim.time()) / (2.0 * M_PI); };
  make_directories(paths.pictures());
  io::SnapshotSeries snapshots = o.resume ? io::SnapshotSeries::reopen(paths.snapshots(), "particles", sim.step_count())
                                          : io::SnapshotSeries(paths.snapshots());
  std::vector<double> pictures = b.pictures_at;
  if (pictures.empty()) pictures = {0.0, 0.5 * b.revolutions, b.revolutions};

  // Event schedule in revolutions: the next multiple of each interval.
  auto next_multiple = [](double now, double interval) {
    return interval > 0 ? (std::floor(now / interval + 1e-9) + 1.0) * interval : 1e300;
  };
  auto observe = [&](double n_rev, bool force_all) {
    const HostParticles h = sim.download();
    const auto body = to_body_frame(h.x, sim.body_motion().rotation, world.model.rotation.centre);
    if (force_all || is_multiple(n_rev, b.analysis_interval)) {
      samples.push_back(mixing_sample(body, h.species, world.analysis, n_rev, sim.time()));
      analysis::write_time_series_csv(paths.mixing(), samples);
    }
    if (force_all || is_multiple(n_rev, b.snapshot_interval)) snapshots.append(make_frame(h, body, sim.time(), n_rev, sim.step_count()));
    for (double p : pictures)
      if (std::fabs(p - n_rev) < 1e-6 * std::max(1.0, p)) write_pictures(body, h, world, b, n_rev, paths.pictures());
  };

  if (!o.resume) observe(0.0, true);
  const double end = o.stop_after_revolutions >= 0 ? std::min(o.stop_after_revolutions, b.revolutions) : b.revolutions;
  Progress progress(b.revolutions, "revolutions");
  const auto wall_start = std::chrono::steady_clock::now();
  const long steps_start = sim.step_count();
  while (revolutions() < end - 1e-9) {
    const double now = revolutions();
    double target = std::min({next_multiple(now, b.analysis_interval), next_multiple(now, b.snapshot_interval),
                              next_multiple(now, b.checkpoint_interval), end});
    for (double p : pictures)
      if (p > now + 1e-9) target = std::min(target, p);
    // Step until the body has turned to the target; one step beyond is never
    // taken: the last step lands on or just past it.
    while (revolutions() < target - 1e-9) {
      const double speed = std::max(sim.body_motion().omega, 0.05 * rotation.omega) / (2.0 * M_PI);
      const long steps = std::max(1L, static_cast<long>(std::floor((target - revolutions()) / (speed * sim.dt()))));
      step(std::min(steps, 2000L));
      if (interrupted) break;
    }
    if (interrupted) {
      save(paths.checkpoint());
      throw RunAborted("interrupted at " + fmt("%.4g", revolutions()) + " revolutions; checkpoint " + paths.checkpoint() +
                       " written; continue with --resume");
    }
    checked();
    const double n_rev = target;
    observe(n_rev, false);
    if (is_multiple(n_rev, b.checkpoint_interval) || n_rev >= end - 1e-9)
      save(paths.checkpoint());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const double rate = seconds > 0 ? double(sim.step_count() - steps_start) * sim.particle_count() / seconds : 0.0;
    if (!o.quiet) progress.update(n_rev, fmt("%.3g particle-steps/s", rate));
  }
  progress.finish();
  if (end < b.revolutions) {
    std::cout << "tumble: stopped after " << end << " revolutions as asked; continue with --resume\n";
    return 0;
  }

  const analysis::IndexRates rates = analysis::fit_index_rates(samples);
  analysis::write_rates_csv(paths.rates(), rates);
  std::string message;
  const bool plotted = analysis::plot_mixing_curves(samples, paths.curves(), "tumble: " + c.path, &message, rates);
  io::write_file_atomically(paths.done_marker(), "finished at t = " + fmt("%.9g", sim.time()) + " s\n");
  std::cout << "tumble: " << sim.particle_count() << " particles, " << b.revolutions << " revolutions on "
            << backend_name<Space>() << "\n"
            << "  mixing rate k per revolution: full " << analysis::rate_summary(rates.full) << ", axial " << analysis::rate_summary(rates.axial)
            << ", radial " << analysis::rate_summary(rates.radial) << "\n"
            << "  time series: " << paths.mixing() << "\n  rates:       " << paths.rates() << "\n"
            << "  curves:      " << (plotted ? paths.curves() : "(not plotted: " + message + ")") << "\n"
            << "  pictures:    " << paths.pictures() << "/\n  snapshots:   " << snapshots.xdmf_path()
            << " (open in ParaView)\n  checkpoint:  " << paths.checkpoint() << "\n";
  return 0;
}

// The resolved case as "[table] key" -> "key = value", without the grid
// cache directory: where grids are cached does not change the physics, so a
// resumed run may use another.
std::map<std::string, std::string> physics_entries(const std::string& text) {
  std::istringstream in(text);
  std::map<std::string, std::string> entries;
  std::string table;
  int array_index = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    if (line[0] == '[') {
      table = line;
      if (line.rfind("[[", 0) == 0) table += " #" + std::to_string(array_index++);
      continue;
    }
    const std::string key = line.substr(0, line.find(" = "));
    if (key != "cache_dir") entries[table + " " + key] = line;
  }
  return entries;
}

// "[table] key = new (was old)" for every difference, or "" when none.
std::string case_differences(const std::string& saved, const std::string& now) {
  const auto a = physics_entries(saved), b = physics_entries(now);
  std::string out;
  auto add = [&](const std::string& text) { out += (out.empty() ? "" : "; ") + text; };
  for (const auto& [key, line] : b) {
    const auto it = a.find(key);
    if (it == a.end()) add(key.substr(0, key.find(' ')) + " " + line + " (not in the run's case)");
    else if (it->second != line) add(key.substr(0, key.find(' ')) + " " + line + " (was " + it->second.substr(it->second.find(" = ") + 3) + ")");
  }
  for (const auto& [key, line] : a)
    if (!b.count(key)) add(key.substr(0, key.find(' ')) + " " + line + " (missing now)");
  return out;
}

// What a run is made of, built and checked in full before its directory
// is created, so that bad input never leaves files behind.
struct PreparedRun {
  config::CaseConfig config;
  Model explicit_model;             // explicit cases
  std::optional<BlenderWorld> world;  // blender cases
  std::vector<std::string> log;
};

struct RunOnBackend {
  const RunOptions& options;
  const PreparedRun& run;
  const RunPaths& paths;
  template <class Space>
  int operator()() const {
    return run.world ? run_blender<Space>(options, run.config, *run.world, run.log, paths)
                     : run_explicit<Space>(options, run.config, run.explicit_model, paths);
  }
};

RunOptions run_options;

}  // namespace

int run_case(const RunOptions& o, const std::string& backend) {
  // Read and validate everything (case, geometry, filling, time step) before
  // the run directory is touched.
  PreparedRun run;
  const std::string dir = o.out_dir.empty() ? default_run_directory(o.case_path) : o.out_dir;
  run.config = config::read_case(o.case_path, o.overrides);
  const config::CaseConfig& c = run.config;
  if (!c.blender && (o.resume || !o.settled_from.empty()))
    throw InputError("--resume and --from-settled apply to blender cases only");
  if (o.resume) {
    // A resumed run continues the physics it started with: the case given
    // now (file and --set) must resolve to the run's own case.toml.
    const RunPaths probe{dir};
    if (!file_exists(probe.case_copy())) throw InputError("--resume: " + probe.case_copy() + " is missing");
    config::CaseConfig saved = config::read_case(probe.case_copy());
    const std::string changed = case_differences(saved.text, c.text);
    if (!changed.empty())
      throw InputError("--resume: " + o.case_path + (o.overrides.empty() ? "" : " with the --set values") +
                       " differs from the case the run in " + dir + " was started with (" + probe.case_copy() +
                       "): " + changed + ". Resume with the same case and --set values, or start a new run");
    // Continue with the run's own case; only the grid cache may be elsewhere.
    if (saved.blender && c.blender) saved.blender->grid_cache = c.blender->grid_cache;
    run.config = std::move(saved);
  }
  if (c.blender) run.world = make_blender_world(c, run.log);
  else run.explicit_model = config::build_explicit_model(c);
  const RunPaths paths = prepare_run_directory(dir, o.resume);
  if (!o.resume) io::write_file_atomically(paths.case_copy(), c.text);
  return with_backend(backend, RunOnBackend{o, run, paths});
}

Command register_run(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "run a case: an explicit case or a blender mixing study");
  cmd->add_option("case", run_options.case_path, "case file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--set", run_options.overrides, "override a case value, e.g. --set baffle.blade_length=0.16");
  cmd->add_option("--out", run_options.out_dir, "run directory (default runs/<case name>); must be new unless --resume");
  cmd->add_flag("--resume", run_options.resume, "continue the run in --out from its checkpoint");
  cmd->add_option("--from-settled", run_options.settled_from, "start from a settled bed (settled.h5 of an earlier run)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--stop-after", run_options.stop_after_revolutions, "checkpoint and stop after this many revolutions");
  cmd->add_flag("--quiet", run_options.quiet, "no progress lines");
  return {cmd, [](const CommonOptions& common) { return run_case(run_options, common.backend); }};
}

}  // namespace tumble::app

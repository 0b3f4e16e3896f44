// app/blender_run: the phases of a blender study (see the header). Each phase
// is one member of BlenderRun; the Phase recorded in every checkpoint says
// where a resumed run picks up.
#include "app/blender_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "analysis/drive_series.hpp"
#include "analysis/mixing_rate.hpp"
#include "analysis/plots.hpp"
#include "analysis/time_series.hpp"
#include "app/blender_pictures.hpp"
#include "app/checkpoint_file.hpp"
#include "app/event_schedule.hpp"
#include "app/interrupt.hpp"
#include "app/progress.hpp"
#include "app/run_log.hpp"
#include "app/run_phase.hpp"
#include "config/case_diff.hpp"
#include "config/case_file.hpp"
#include "core/error.hpp"
#include "geometry/exact_surfaces.hpp"
#include "io/atomic_file.hpp"
#include "io/provenance.hpp"
#include "io/snapshots.hpp"

#include <nlohmann/json.hpp>

namespace tumble::app {
namespace {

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

// The turning surfaces in the body frame, built once from the case.
// The body's pose and its surfaces at this frame, in the lab frame:
// x_lab = Rot (x_body - c) + c, as the walls turn (walls/wall_spec.hpp).
void add_pose(io::SnapshotFrame& f, const std::vector<BodySurface>& surfaces, const BodyMotion& m, double angle) {
  f.has_pose = true;
  f.rotation_angle = angle;
  f.rotation_matrix.clear();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) f.rotation_matrix.push_back(m.rotation.m[r][c]);
  f.rotation_axis = {m.axis.x, m.axis.y, m.axis.z};
  f.rotation_centre = {m.centre.x, m.centre.y, m.centre.z};
  for (const BodySurface& s : surfaces) {
    io::SnapshotSurface out;
    out.name = surface_file_stem(s.name);
    for (const auto& v : s.mesh.vertices) {
      const Vec3 x{v.x(), v.y(), v.z()};
      const Vec3 lab = s.rotating ? m.rotation * (x - m.centre) + m.centre : x;  // a fixed body is in the lab frame
      out.points.insert(out.points.end(), {lab.x, lab.y, lab.z});
    }
    for (const auto& t : s.mesh.triangles) out.triangles.insert(out.triangles.end(), t.begin(), t.end());
    f.surfaces.push_back(std::move(out));
  }
}

// The last revolution this invocation runs to: --stop-after cuts the study short.
double end_revolution(const RunOptions& o, const config::BlenderConfig& b) {
  return o.stop_after_revolutions >= 0 ? std::min(o.stop_after_revolutions, b.revolutions) : b.revolutions;
}

class BlenderRun {
 public:
  BlenderRun(Engine& engine, const RunOptions& o, const config::CaseConfig& c, const BlenderWorld& world,
             const RunPaths& paths)
      : engine_(engine), o_(o), c_(c), b_(*c.blender), world_(world), paths_(paths),
        events_({b_.analysis_interval, b_.snapshot_interval, b_.checkpoint_interval}, picture_revolutions(b_),
                end_revolution(o, b_)) {
    progress_.case_text = c.text;
    progress_.backend = engine.backend();
  }

  int run() {
    InterruptGuard guard;
    if (o_.resume || !o_.settled_from.empty()) continue_from_checkpoint();
    // After the restore, which sets the step count: summary.json's
    // this_invocation counts only the steps this process took.
    steps_at_start_ = engine_.step_count();
    // A run that colours its bed now takes the revolution-0 sample; one
    // resumed while rotating has it in its time series already.
    const bool rotation_begins = phase_ != Phase::rotating;
    if (phase_ == Phase::settling) {
      const double saving_before = seconds_.checkpoints;
      timed(seconds_.settling, [&] { settle(); });
      seconds_.settling -= seconds_.checkpoints - saving_before;  // settled.h5's save counts as a checkpoint
    }
    if (phase_ == Phase::settled) colour_bed();
    start_rotation(rotation_begins);
    rotate(rotation_begins);
    if (events_.end() < b_.revolutions) {
      std::cout << "tumble: stopped after " << events_.end() << " revolutions as asked; continue with --resume\n";
      return 0;
    }
    return finish();
  }

 private:
  Engine& engine_;
  const RunOptions& o_;
  const config::CaseConfig& c_;
  const config::BlenderConfig& b_;
  const BlenderWorld& world_;
  const RunPaths& paths_;
  const EventSchedule events_;
  Phase phase_ = Phase::settling;
  RunProgress progress_;
  std::string last_checkpoint_ = "none yet";  // named in every report of a stopped run
  std::vector<analysis::MixingSample> samples_;
  std::vector<analysis::DriveSample> drive_;
  RotationSchedule rotation_;
  std::optional<io::SnapshotSeries> snapshots_;
  const std::vector<BodySurface> surfaces_ = body_surfaces(b_);
  const std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
  const std::string started_ = utc_now();
  long steps_at_start_ = 0;
  double settle_energy_ = -1;  // mean kinetic energy per particle when settling ended (this invocation)
  bool settled_quiet_ = false;
  bool picture_note_given_ = false;  // the labels' failure is noted once a run
  // Where this invocation's wall time went (summary.json's
  // this_invocation.phases_s): so that a user can tell the engine's speed
  // (the rotating steps) from what the run adds to it (settling, the
  // analysis, snapshots and pictures, checkpoints). A step returns once the
  // device has run it (the engine reads its stale flag per batch), so the
  // device's time is counted in the phase that asked for it.
  struct PhaseSeconds {
    double settling = 0, rotating_steps = 0, observing = 0, checkpoints = 0;
  } seconds_;
  long rotating_steps_ = 0;

  double wall_seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count(); }
  // The part of `wall` no phase counted: colouring the bed, opening the
  // outputs, the rate fits and the plot of the curves at the end.
  double other_seconds(double wall) const {
    return std::max(0.0, wall - seconds_.settling - seconds_.rotating_steps - seconds_.observing - seconds_.checkpoints);
  }
  // The engine's speed as the rotation saw it, without what the run adds.
  double rotating_rate() const {
    return seconds_.rotating_steps > 0 ? double(rotating_steps_) * engine_.particle_count() / seconds_.rotating_steps : 0.0;
  }

  // Runs `action`, adding its wall time to `into`.
  template <class Action>
  void timed(double& into, Action&& action) {
    const auto start = std::chrono::steady_clock::now();
    action();
    into += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  void save(const std::string& path) {
    progress_.phase = phase_name(phase_);
    timed(seconds_.checkpoints, [&] { write_checkpoint(path, engine_.checkpoint(), progress_); });
    last_checkpoint_ = path + " (t = " + format_number("%.6g", engine_.time()) + " s)";
  }

  // A lost particle or NaN found while stepping stops the run with the last
  // checkpoint named, so the user knows where to go back to.
  template <class Action>
  void guarded(Action&& action) {
    try {
      action();
    } catch (const RunAborted& e) {
      throw RunAborted(std::string(e.what()) + "; last checkpoint: " + last_checkpoint_);
    }
  }
  void step(long n) { guarded([&] { engine_.run_steps(n); }); }
  void checked() { guarded([&] { engine_.check_health(); }); }

  double revolutions() const { return rotation_.angle_at(engine_.time()) / (2.0 * M_PI); }

  void continue_from_checkpoint();
  void restore_samples(const std::string& from, const RunProgress& saved, double time);
  void settle();
  void colour_bed();
  void start_rotation(bool rotation_begins);
  void rotate(bool rotation_begins);
  void step_to(double target);
  void observe(double n_rev, bool force_all);
  void write_summary(const analysis::IndexRates& rates) const;
  int finish();
  std::string plot_title() const;
  std::string surface_sizes() const;
};

// The file --resume continues from: the run's checkpoint, or its settled
// bed when that is later (a run killed after settling and before its first
// rotation checkpoint) or the only one there.
std::string resume_source(const RunPaths& paths) {
  const bool have_checkpoint = file_exists(paths.checkpoint()), have_settled = file_exists(paths.settled());
  if (!have_settled) return paths.checkpoint();
  if (!have_checkpoint) return paths.settled();
  return checkpoint_time(paths.settled()) > checkpoint_time(paths.checkpoint()) ? paths.settled() : paths.checkpoint();
}

// --resume continues the run's own checkpoint (and its mixing samples);
// --from-settled starts a new run from another run's settled bed.
void BlenderRun::continue_from_checkpoint() {
  RunProgress saved;
  const std::string from = o_.resume ? resume_source(paths_) : o_.settled_from;
  const SimulationCheckpoint cp = read_checkpoint(from, saved);
  phase_ = parse_phase(saved.phase, from);
  if (!o_.resume && phase_ != Phase::settled)
    throw InputError("--from-settled: " + from + " holds a '" + saved.phase +
                     "' state, not a settled bed; give the settled.h5 of a run that finished settling");
  // The analysis knows two species (0 = A, 1 = B); the engine any >= 0.
  const auto species = cp.arrays.int32s.find("species");
  if (species != cp.arrays.int32s.end())
    for (const std::int32_t sp : species->second.values)
      if (sp != 0 && sp != 1)
        throw InputError("checkpoint " + from + ": species " + std::to_string(sp) +
                         " (a blender run has species 0 and 1 only; the file was changed or damaged)");
  engine_.restore(cp);
  progress_.rotation_start = saved.rotation_start;
  last_checkpoint_ = from;
  if (o_.resume) restore_samples(from, saved, cp.time);
  if (!o_.quiet)
    std::cerr << "tumble: continuing from " << from << " (t = " << engine_.time() << " s, phase " << saved.phase << ")\n";
}

// The time series as it stood at the checkpoint, written back to mixing.csv
// byte for byte: samples a killed run took after its checkpoint are taken
// again, never twice. Checkpoints from before the series was kept in them:
// the samples of mixing.csv up to the checkpoint's time.
void BlenderRun::restore_samples(const std::string& from, const RunProgress& saved, double time) {
  samples_.clear();
  drive_.clear();
  if (phase_ != Phase::rotating) {
    std::remove(paths_.mixing().c_str());  // rewritten from revolution 0
    std::remove(paths_.drive().c_str());
    return;
  }
  if (saved.has_drive) {
    drive_ = analysis::parse_drive_series(saved.drive_csv, from + " (attribute drive_csv)");
    progress_.drive_csv = saved.drive_csv;
    io::write_file_atomically(paths_.drive(), saved.drive_csv);
  } else {
    std::remove(paths_.drive().c_str());  // a checkpoint from before drive.csv: it starts here
  }
  if (saved.has_mixing) {
    samples_ = analysis::parse_time_series(saved.mixing_csv, from + " (attribute mixing_csv)");
    progress_.mixing_csv = saved.mixing_csv;
    io::write_file_atomically(paths_.mixing(), saved.mixing_csv);
    return;
  }
  if (!file_exists(paths_.mixing())) return;
  for (const analysis::MixingSample& s : analysis::read_time_series_csv(paths_.mixing()))
    if (s.time_s <= time) samples_.push_back(s);
  progress_.mixing_csv = analysis::format_time_series(samples_);
  io::write_file_atomically(paths_.mixing(), progress_.mixing_csv);
}

// Settles with the vessel at rest until the bed is quiet (mean kinetic
// energy per particle below settle_energy, after a first 0.05 s) or
// settle_time has passed, in chunks of 0.01 s.
void BlenderRun::settle() {
  const long chunk = std::max(1L, std::lround(0.01 / engine_.dt()));
  Progress settling(b_.settle_time, "s settling");
  while (engine_.time() < b_.settle_time) {
    step(chunk);
    checked();
    const double mean_energy = engine_.kinetic_energy() / engine_.particle_count();
    if (!o_.quiet) settling.update(engine_.time(), "mean kinetic energy " + format_number("%.3g", mean_energy) + " J");
    settle_energy_ = mean_energy;
    if (mean_energy < b_.settle_energy && engine_.time() > 0.05) break;
    if (interrupted()) {
      save(paths_.checkpoint());
      throw RunAborted("interrupted while settling at t = " + format_number("%.4g", engine_.time()) +
                       " s; checkpoint " + paths_.checkpoint() + " written; continue with --resume");
    }
  }
  settling.finish();
  settled_quiet_ = settle_energy_ < b_.settle_energy;
  if (!settled_quiet_)
    std::cerr << "warning: settling stopped at its time limit (fill.settle_time = " << b_.settle_time
              << " s) with a mean kinetic energy of " << format_number("%.3g", settle_energy_) << " J per particle, "
              << format_number("%.3g", settle_energy_ / b_.settle_energy)
              << " times fill.settle_energy: the bed may still be moving; raise fill.settle_time\n";
  phase_ = Phase::settled;
  save(paths_.settled());
}

// Colours the settled bed by the loading profile, in the body frame, which
// at rest is the lab frame; the rotation starts now.
void BlenderRun::colour_bed() {
  const HostParticles h = engine_.download();
  const RotationSchedule& r = world_.model.rotation;
  std::vector<std::array<double, 3>> by_id(h.n);
  const auto body = to_body_frame(h.x, Mat3{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, r.centre);
  for (int i = 0; i < h.n; ++i) by_id[h.id[i]] = body[i];
  engine_.set_species_by_id(loading_species(b_.loading, by_id, r.axis, r.centre, b_.seed));
  phase_ = Phase::rotating;
  progress_.rotation_start = engine_.time();
  if (!o_.quiet)
    std::cerr << "tumble: settled at t = " << engine_.time() << " s; loading '" << b_.loading << "', rotating\n";
}

// Turns the body from rotation_start on, and opens the picture folder and
// the snapshot series (continued on --resume from the checkpoint's step).
void BlenderRun::start_rotation(bool rotation_begins) {
  rotation_ = world_.model.rotation;
  rotation_.enabled = true;
  rotation_.start_time = progress_.rotation_start;
  engine_.set_rotation(rotation_);
  make_directories(paths_.pictures());
  if (o_.resume && !rotation_begins) {
    snapshots_.emplace(io::SnapshotSeries::reopen(paths_.snapshots(), "particles", engine_.step_count()));
    return;
  }
  // The rotation begins in this invocation: frames an earlier attempt wrote
  // after the same bed was settled are written again from revolution 0.
  if (o_.resume) io::SnapshotSeries::remove(paths_.snapshots(), "particles");
  snapshots_.emplace(paths_.snapshots());
}

// Steps from event to event until the end, observing and checkpointing at
// each. An interrupt (Ctrl-C, SIGTERM) is honoured after the event the
// steps reached has been observed and checkpointed, so a resumed run takes
// every sample and frame the uninterrupted run takes.
void BlenderRun::rotate(bool rotation_begins) {
  if (rotation_begins) timed(seconds_.observing, [&] { observe(0.0, true); });
  Progress progress(b_.revolutions, "revolutions");
  const auto wall_start = std::chrono::steady_clock::now();
  const long steps_start = engine_.step_count();
  while (!events_.finished(revolutions())) {
    const double target = events_.next_after(revolutions());
    const long steps_before = engine_.step_count();
    timed(seconds_.rotating_steps, [&] { step_to(target); });
    rotating_steps_ += engine_.step_count() - steps_before;
    const bool reached = revolutions() >= target - 1e-9;
    if (reached) {
      checked();
      timed(seconds_.observing, [&] { observe(target, false); });
      if (events_.checkpoint_due(target) || interrupted()) save(paths_.checkpoint());
    }
    if (interrupted()) {
      if (!reached) save(paths_.checkpoint());
      throw RunAborted("interrupted at " + format_number("%.4g", revolutions()) + " revolutions; checkpoint " +
                       paths_.checkpoint() + " written; continue with --resume");
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    const double rate = seconds > 0 ? double(engine_.step_count() - steps_start) * engine_.particle_count() / seconds : 0.0;
    if (!o_.quiet) progress.update(target, format_number("%.3g particle-steps/s", rate));
  }
  progress.finish();
}

// Steps until the body has turned to `target`: as many steps as reach the
// time the rotation schedule turns it there (RotationSchedule::
// time_at_angle, exact through the ramp), so the last step lands on the
// target or less than one step past it, and the sample there is labelled
// with the revolution it was taken at. At most 2000 steps per call, so an
// interrupt is seen soon.
void BlenderRun::step_to(double target) {
  const double t_target = rotation_.time_at_angle(2.0 * M_PI * target);
  while (revolutions() < target - 1e-9) {
    const double left = std::ceil((t_target - engine_.time()) / engine_.dt() - 1e-6);
    const long steps = left >= 1.0 ? static_cast<long>(std::min(left, 2000.0)) : 1L;
    step(steps);
    if (interrupted()) break;
  }
}

// The outputs due at `n_rev` (all of them with force_all, at the start).
void BlenderRun::observe(double n_rev, bool force_all) {
  const HostParticles h = engine_.download();
  const auto body = to_body_frame(h.x, engine_.body_motion().rotation, world_.model.rotation.centre);
  if (force_all || events_.analysis_due(n_rev)) {
    samples_.push_back(mixing_sample(body, h.species, world_.analysis, n_rev, engine_.time()));
    // The texts written are the ones checkpoints keep (save() reads them).
    progress_.mixing_csv = analysis::format_time_series(samples_);
    io::write_file_atomically(paths_.mixing(), progress_.mixing_csv);
    const double torque = engine_.drive_torque();
    drive_.push_back({n_rev, engine_.time(), torque, torque * engine_.body_motion().omega + 0.0});  // + 0.0: no -0 at rest
    progress_.drive_csv = analysis::format_drive_series(drive_);
    io::write_file_atomically(paths_.drive(), progress_.drive_csv);
  }
  if (force_all || events_.snapshot_due(n_rev)) {
    io::SnapshotFrame frame = make_frame(h, body, engine_.time(), n_rev, engine_.step_count());
    add_pose(frame, surfaces_, engine_.body_motion(), rotation_.angle_at(engine_.time()));
    snapshots_->append(frame);
  }
  if (events_.pictures_due(n_rev) > 0) {
    const PictureLabels labels{plot_title(), engine_.time(), surfaces_};
    const std::string problem = write_pictures(body, h, world_.model.rotation, b_, n_rev, labels, paths_.pictures());
    if (!problem.empty() && !picture_note_given_) {
      std::cerr << "note: pattern pictures drawn without their labels (" << problem << ")\n";
      picture_note_given_ = true;
    }
  }
}

// summary.json: the run in one small machine-readable file (for sweeps,
// scripts and the study report). Wall time and speed are this
// invocation's (a resumed run reports the part it ran).
void BlenderRun::write_summary(const analysis::IndexRates& rates) const {
  using nlohmann::json;
  const auto index = [](const analysis::IndexResult& r) {
    return json{{"lacey", r.lacey}, {"rsd", r.rsd}, {"status", analysis::to_string(r.status)}};
  };
  const auto fit = [](const analysis::RateFit& f) {
    const json k_stderr = std::isfinite(f.k_stderr) ? json(f.k_stderr) : json(nullptr);
    return json{{"k_per_revolution", f.k}, {"k_stderr", k_stderr}, {"m0", f.m0}, {"rms_residual", f.rms_residual},
                {"points", f.points}, {"ok", f.ok}, {"message", f.message}};
  };
  const double seconds = wall_seconds();
  const long steps = engine_.step_count() - steps_at_start_;
  json j;
  j["tumble_version"] = io::provenance().version;
  j["command_line"] = io::provenance().command_line;
  j["case"] = c_.path;
  j["backend"] = engine_.backend();
  j["device"] = engine_.device();
  j["particles"] = engine_.particle_count();
  j["time_step_s"] = engine_.dt();
  j["settled_at_s"] = progress_.rotation_start;
  if (settle_energy_ >= 0)  // known when this invocation settled the bed
    j["settling"] = {{"mean_kinetic_energy_j", settle_energy_}, {"target_j", b_.settle_energy}, {"quiet", settled_quiet_}};
  j["revolutions"] = b_.revolutions;
  j["simulated_time_s"] = engine_.time();
  j["steps"] = engine_.step_count();
  j["samples"] = samples_.size();
  if (!samples_.empty()) {
    const analysis::MixingSample& last = samples_.back();
    j["final"] = {{"revolutions", last.revolutions}, {"full", index(last.full)}, {"axial", index(last.axial)},
                  {"radial", index(last.radial)}};
  }
  // Wall contacts that found no free history slot (walls/wall_forces.hpp):
  // 0 in a healthy run; counted since the run started or was resumed.
  j["wall_history_lost"] = engine_.counters().wall_history_lost;
  j["rates"] = {{"full", fit(rates.full)}, {"axial", fit(rates.axial)}, {"radial", fit(rates.radial)}};
  const analysis::DriveSummary drive = analysis::summarise_drive(drive_, progress_.rotation_start + b_.ramp_time);
  j["drive"] = {{"samples_at_full_speed", drive.count}, {"mean_torque_nm", drive.mean_torque_nm},
                {"mean_power_w", drive.mean_power_w}, {"max_abs_torque_nm", drive.max_abs_torque_nm}};
  j["this_invocation"] = {
      {"started", started_},
      {"finished", utc_now()},
      {"wall_time_s", seconds},
      {"steps", steps},
      {"particle_steps_per_s", seconds > 0 ? double(steps) * engine_.particle_count() / seconds : 0.0},
      {"phases_s",
       {{"settling", seconds_.settling},
        {"rotating_steps", seconds_.rotating_steps},
        {"observing", seconds_.observing},
        {"checkpoints", seconds_.checkpoints},
        {"other", other_seconds(seconds)}}},
      {"rotating_steps", rotating_steps_},
      {"rotating_particle_steps_per_s", rotating_rate()}};
  io::write_file_atomically(paths_.summary(), j.dump(2) + "\n");
}

// "; vessel.xdmf 20 triangles (1.0 kB a frame), ...": the turning
// surfaces beside the particles, and what they add to each frame.
std::string BlenderRun::surface_sizes() const {
  std::string out;
  for (const BodySurface& s : surfaces_) {
    const double bytes = 24.0 * s.mesh.vertices.size() + 12.0 * s.mesh.triangles.size();
    out += (out.empty() ? "; " : ", ") + surface_file_stem(s.name) + ".xdmf " + std::to_string(s.mesh.triangles.size()) +
           " triangles (" + format_number("%.1f", bytes / 1000.0) + " kB a frame)";
  }
  return out;
}

// The title of the run's plots: the case file and the values this run has
// in place of the file's (its --set values, a sweep point's varied keys),
// from the resolved case, so a resumed run is titled as it started.
std::string BlenderRun::plot_title() const {
  std::string title = "tumble: " + c_.path;
  try {
    const auto file = config::physics_entries(config::read_case(c_.path, {}, c_.resource_dir).text);
    std::string changed;
    for (const auto& [key, line] : config::physics_entries(c_.text)) {
      const auto it = file.find(key);
      if (it != file.end() && it->second == line) continue;
      // "[blender] revolutions" and "revolutions = 0.25" -> blender.revolutions=0.25, as --set says it.
      const std::size_t close = key.find(']'), equals = line.find(" = ");
      const std::string table = close == std::string::npos ? "" : key.substr(1, close - 1);
      const std::string name = line.substr(0, equals);
      const std::string value = equals == std::string::npos ? line : line.substr(equals + 3);
      changed += (changed.empty() ? "" : ", ") + (table.empty() ? "" : table + ".") + name + "=" + value;
    }
    if (!changed.empty()) title += " with " + changed;
  } catch (const std::exception&) {
    // The case file was changed or moved since: the path alone.
  }
  return title;
}

// The study's results: rates, curves, the DONE marker and the summary.
int BlenderRun::finish() {
  const analysis::IndexRates rates = analysis::fit_index_rates(samples_);
  analysis::write_rates_csv(paths_.rates(), rates);
  std::string message;
  const bool plotted = analysis::plot_mixing_curves(samples_, paths_.curves(), plot_title(), &message, rates);
  write_summary(rates);
  if (const long lost = engine_.counters().wall_history_lost; lost > 0)
    std::cerr << "warning: " << lost << " wall contact steps found all " << wall_history_slots
              << " history slots of their particle taken, and restarted their tangential history at zero "
                 "(a particle touching more walls at once than that)\n";
  io::write_file_atomically(paths_.done_marker(), "finished at t = " + format_number("%.9g", engine_.time()) + " s\n");
  std::cout << "tumble: " << engine_.particle_count() << " particles, " << b_.revolutions << " revolutions on "
            << engine_.backend() << "\n"
            << "  mixing rate k per revolution: full " << analysis::rate_summary(rates.full) << ", axial "
            << analysis::rate_summary(rates.axial) << ", radial " << analysis::rate_summary(rates.radial) << "\n"
            << "  time series: " << paths_.mixing() << "\n  drive:       " << paths_.drive() << "\n  rates:       "
            << paths_.rates() << "\n"
            << "  curves:      " << (plotted ? paths_.curves() : "(not plotted: " + message + ")") << "\n"
            << "  pictures:    " << paths_.pictures() << "/\n  snapshots:   " << snapshots_->xdmf_path()
            << " (open in ParaView)" << surface_sizes() << "\n  checkpoint:  " << paths_.checkpoint() << "\n  summary:     " << paths_.summary()
            << "\n";
  const double wall = wall_seconds();
  std::cout << "  wall time:   " << format_number("%.1f", wall) << " s: settling " << format_number("%.1f", seconds_.settling)
            << ", rotating steps " << format_number("%.1f", seconds_.rotating_steps) << " ("
            << format_number("%.3g", rotating_rate()) << " particle-steps/s), analysis and outputs "
            << format_number("%.1f", seconds_.observing) << ", checkpoints " << format_number("%.1f", seconds_.checkpoints)
            << ", other " << format_number("%.1f", other_seconds(wall)) << "\n";
  return 0;
}

}  // namespace

void print_setup_log(const RunOptions& o, const std::vector<std::string>& log) {
  if (o.quiet) return;
  for (const auto& line : log) std::cerr << "tumble: " << line << "\n";
}

int run_blender(Engine& engine, const RunOptions& o, const config::CaseConfig& c, const BlenderWorld& world,
                const RunPaths& paths) {
  return BlenderRun(engine, o, c, world, paths).run();
}

}  // namespace tumble::app

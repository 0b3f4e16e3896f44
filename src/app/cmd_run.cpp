// app/cmd_run: `tumble run CASE`. Reads and checks the case in full, prepares
// the run directory, makes the engine for the chosen backend and hands it to
// the explicit-case runner (app/explicit_run) or the blender study
// (app/blender_run). Host only: the backend is chosen in make_engine.
#include <cstdio>
#include <iostream>
#include <optional>

#include "app/blender_run.hpp"
#include "app/blender_setup.hpp"
#include "app/commands.hpp"
#include "app/explicit_run.hpp"
#include "app/interrupt.hpp"
#include "app/run_directory.hpp"
#include "app/run_log.hpp"
#include "app/run_options.hpp"
#include "config/case_diff.hpp"
#include "config/case_reader.hpp"
#include "config/case_file.hpp"
#include "config/model_builder.hpp"
#include "core/error.hpp"
#include "integration/engine.hpp"
#include "io/atomic_file.hpp"

namespace tumble::app {
namespace {

// What a run is made of, built and checked in full before its directory
// is created, so that bad input never leaves files behind.
struct PreparedRun {
  config::CaseConfig config;
  Model explicit_model;               // explicit cases
  std::optional<BlenderWorld> world;  // blender cases
  std::vector<std::string> log;
};

// A resumed run continues the physics it started with: the case given now
// (file and --set) must resolve to the run's own case.toml. The one
// exception is a longer run: when only blender.revolutions differs and
// grows, the run is extended (`extended` set; the returned case has the new
// length). Returns that case, with only the grid cache taken from the case
// given now.
config::CaseConfig case_to_resume(const RunOptions& o, const config::CaseConfig& now, const std::string& dir,
                                  bool& extended) {
  const RunPaths probe{dir};
  extended = false;
  if (!file_exists(probe.case_copy())) throw InputError("--resume: " + probe.case_copy() + " is missing");
  config::CaseConfig saved = read_run_case(probe);
  const std::string changed = config::case_differences(saved.text, now.text);
  if (!changed.empty() && saved.blender && now.blender && now.blender->revolutions != saved.blender->revolutions) {
    const std::string set = "blender.revolutions=" + config::format_number(now.blender->revolutions);
    config::CaseConfig longer = config::read_case_text(saved.text, probe.case_copy(), {set}, saved.resource_dir);
    if (config::case_differences(longer.text, now.text).empty()) {
      if (now.blender->revolutions < saved.blender->revolutions)
        throw InputError("--resume --set " + set + ": the run in " + dir + " was started for " +
                         config::format_number(saved.blender->revolutions) +
                         " revolutions; a run can be extended, not shortened (use --stop-after to stop early)");
      extended = true;
      saved = std::move(longer);
    }
  }
  if (!changed.empty() && !extended)
    throw InputError("--resume: " + o.case_path + (o.overrides.empty() ? "" : " with the --set values") +
                     " differs from the case the run in " + dir + " was started with (" + probe.case_copy() +
                     "): " + changed + ". Resume with the same case and --set values (only blender.revolutions may "
                     "grow, to extend the run), or start a new run");
  if (saved.blender && now.blender) saved.blender->grid_cache = now.blender->grid_cache;
  return saved;
}

int run_prepared(const RunOptions& o, const std::string& backend, const PreparedRun& run, const RunPaths& paths) {
  if (run.world) {
    print_setup_log(o, run.log);
    const auto engine = make_engine(backend, run.world->model);
    return run_blender(*engine, o, run.config, *run.world, paths);
  }
  const auto engine = make_engine(backend, run.explicit_model);
  return run_explicit(*engine, o, run.config, paths);
}

RunOptions run_options;

}  // namespace

int run_case(const RunOptions& o, const std::string& backend) {
  // Read and validate everything (case, geometry, filling, time step) before
  // the run directory is touched.
  // SIGINT and SIGTERM only raise a flag from here on: during the set-up
  // the run stops before its directory is made; later, the run loops stop
  // at a clean point with a checkpoint (app/blender_run, app/explicit_run).
  const InterruptGuard guard;
  PreparedRun run;
  const std::string dir = o.out_dir.empty() ? default_run_directory(o.case_path) : o.out_dir;
  // A mesh edited (or gone) since the run started is named before the case
  // is read, which would otherwise fail on a missing file without saying
  // that the run needs it, or read an edited one without noticing.
  const bool meshes_checked = o.resume && check_mesh_record(RunPaths{dir});
  run.config = config::read_case(o.case_path, o.overrides);
  const config::CaseConfig& c = run.config;
  if (!c.blender && (o.resume || !o.settled_from.empty()))
    throw InputError("--resume and --from-settled apply to blender cases only");
  bool extended = false;
  if (o.resume) run.config = case_to_resume(o, c, dir, extended);
  const bool record_meshes = o.resume && !meshes_checked && !case_mesh_files(c).empty();
  if (record_meshes)
    std::cerr << "warning: " << RunPaths{dir}.mesh_record() << " is missing (a run started before tumble recorded "
              << "its mesh files): whether a mesh was edited since the run started cannot be checked; their contents "
              << "now are recorded for later resumes\n";
  if (c.blender) run.world = make_blender_world(c, run.log);
  else run.explicit_model = config::build_explicit_model(c);
  for (const std::string& w : c.warnings) std::cerr << "warning: " << w << "\n";
  if (const std::string w = config::case_time_step_warning(c); !w.empty()) std::cerr << "warning: " << w << "\n";
  if (interrupted()) throw RunAborted("interrupted during the set-up; nothing was written");
  const RunPaths paths = prepare_run_directory(dir, o.resume);
  const RunLock lock(paths.dir);
  if (o.resume) remove_stale_temporaries(paths.dir);
  start_run_log(paths.log(), backend);
  if (extended) {
    // The run's case now asks for more revolutions; it is no longer done.
    std::cerr << "tumble: extending the run in " << paths.dir << " to " << run.config.blender->revolutions
              << " revolutions\n";
    write_run_case(paths, run.config);
    std::remove(paths.done_marker().c_str());
  }
  if (!o.resume) write_run_case(paths, c);
  else if (record_meshes && !extended) write_mesh_record(paths, c);
  if (o.resume && !file_exists(paths.checkpoint()) && !file_exists(paths.settled())) {
    // Stopped (killed, disk full) before its first checkpoint: nothing was
    // computed that could be continued, so the run starts again in place.
    std::cerr << "tumble: nothing to continue from in " << paths.dir
              << " (no checkpoint or settled bed yet); starting the run again\n";
    RunOptions again = o;
    again.resume = false;
    return run_prepared(again, backend, run, paths);
  }
  return run_prepared(o, backend, run, paths);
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
  return {cmd, [](const CommonOptions& common) {
            RunOptions o = run_options;
            o.quiet = o.quiet || common.quiet;  // tumble --quiet run ... as well as tumble run ... --quiet
            return run_case(o, common.backend);
          }};
}

}  // namespace tumble::app

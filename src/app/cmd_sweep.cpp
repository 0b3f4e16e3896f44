// app/cmd_sweep: `tumble sweep CASE --vary key=v1,v2,...` runs every
// combination of the varied values, one run directory each, and writes a
// summary table and a plot of the mixing rates against the first varied
// parameter. Re-running the same command resumes: finished runs (DONE) are
// skipped, checkpointed ones continue, and an incomplete directory without a
// checkpoint is set aside (renamed, never deleted) and started again.
// --jobs N runs up to N points at once as separate processes
// (app/sweep_workers); a failed point does not stop the others.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <cstdlib>
#include <sstream>
#include <thread>

#include "analysis/plots.hpp"
#include "analysis/time_series.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/run_directory.hpp"
#include "app/run_log.hpp"
#include "app/run_options.hpp"
#include "app/sweep_slurm.hpp"
#include "app/sweep_workers.hpp"
#include "config/case_diff.hpp"
#include "config/case_file.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/csv_writer.hpp"

#include <nlohmann/json.hpp>

namespace tumble::app {
namespace {

struct SweepOptions {
  std::string case_path;
  std::vector<std::string> vary;
  std::vector<std::string> overrides;
  std::string out_dir;
  double stop_after = -1;
  int jobs = 1;              // points at once; 1: one after another in this process
  std::vector<int> devices;  // GPUs for the workers (--backend cuda); empty: every visible one
  bool slurm = false;        // write the Slurm job-array script instead of running
  bool submit = false;       // ... and sbatch it
  SlurmOptions slurm_options;
  std::string collect_dir;   // --collect: only the summary of the sweep in this folder
} sweep_options;

// The sweep's definition, kept in <sweep>/sweep.json, so that `--collect`
// (after a Slurm job array, or any time) knows the points without the
// command line.
void write_definition(const SweepOptions& o, const std::string& root) {
  nlohmann::json j;
  j["case"] = std::filesystem::absolute(o.case_path).string();
  j["vary"] = o.vary;
  j["set"] = o.overrides;
  j["stop_after"] = o.stop_after;
  io::write_file_atomically(root + "/sweep.json", j.dump(2) + "\n");
}

SweepOptions read_definition(const std::string& root) {
  const std::string path = root + "/sweep.json";
  if (!file_exists(path))
    throw InputError("tumble sweep --collect: " + path + " is missing (not a sweep folder, or one made before 2026-12-17)");
  SweepOptions o;
  try {
    std::ifstream in(path);
    const nlohmann::json j = nlohmann::json::parse(in);
    o.case_path = j.at("case").get<std::string>();
    o.vary = j.at("vary").get<std::vector<std::string>>();
    o.overrides = j.at("set").get<std::vector<std::string>>();
    o.stop_after = j.value("stop_after", -1.0);
  } catch (const std::exception& e) {
    throw InputError("tumble sweep --collect: " + path + " cannot be read: " + e.what());
  }
  o.out_dir = root;
  return o;
}

struct Axis {
  std::string key;
  std::vector<std::string> values;
};

Axis parse_vary(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError("--vary " + text + ": expected key=v1,v2,...");
  Axis a{text.substr(0, eq), {}};
  std::stringstream values(text.substr(eq + 1));
  for (std::string v; std::getline(values, v, ',');)
    if (!v.empty()) a.values.push_back(v);
  if (a.values.empty()) throw InputError("--vary " + text + ": no values");
  return a;
}

std::string safe_name(const std::string& s) {
  std::string out;
  for (char ch : s) out += (std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '_') ? ch : '_';
  return out;
}

// The options of one run of the sweep: the sweep's case and --set values
// plus this combination's values; `name` receives its directory name.
RunOptions combination_run(const SweepOptions& o, const std::vector<Axis>& axes, const std::vector<std::size_t>& index,
                           const std::string& root, std::string& name) {
  RunOptions run;
  run.case_path = o.case_path;
  run.overrides = o.overrides;
  run.stop_after_revolutions = o.stop_after;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const std::string& value = axes[k].values[index[k]];
    run.overrides.push_back(axes[k].key + "=" + value);
    name += (name.empty() ? "" : "_") + safe_name(axes[k].key + "=" + value);
  }
  run.out_dir = root + "/" + name;
  return run;
}

// The finished run of a point must have run what the point asks for now:
// the same case, and the same bytes of every mesh file it read.
void check_finished_point(const RunPaths& paths, const std::string& name, const config::CaseConfig& now) {
  if (!file_exists(paths.case_copy()))
    throw InputError("tumble sweep: point " + name + " is marked finished but " + paths.case_copy() +
                     " is missing; move " + paths.dir + " away to run it again");
  // A mesh file edited since the point ran would make its row in the
  // summary describe another vessel or body than the case names now.
  check_mesh_record(paths, "tumble sweep: point " + name,
                    "nothing was run. Restore the file the point ran with, give a new --out for the sweep with the "
                    "mesh as it is now, or move " + paths.dir + " away to run that point again");
  const std::string changed = config::case_differences(read_run_case(paths).text, now.text);
  if (!changed.empty())
    throw InputError("tumble sweep: point " + name + " finished earlier with a different case (" + changed +
                     "); nothing was run. Give a new --out for the changed sweep, or move " + paths.dir +
                     " away to run that point again");
}

// Skips a finished run (run_sweep has checked that it ran this point's
// case), resumes a checkpointed one, sets an incomplete one aside and
// starts it again.
// With --quiet only the note that a folder was moved aside is printed (it
// tells where a user's files went).
// False for a finished point (skipped); otherwise sets run.resume when it
// has a checkpoint, or sets an incomplete folder aside.
bool prepare_point(RunOptions& run, const std::string& name, bool quiet) {
  const RunPaths paths{run.out_dir};
  if (file_exists(paths.done_marker())) {
    if (!quiet) std::fprintf(stderr, "tumble sweep: %s finished earlier, skipped (same case)\n", name.c_str());
    return false;
  }
  if (file_exists(paths.checkpoint())) {
    run.resume = true;
  } else if (file_exists(run.out_dir)) {
    const std::string aside = run.out_dir + ".incomplete-" + std::to_string(std::time(nullptr));
    std::filesystem::rename(run.out_dir, aside);
    std::fprintf(stderr, "tumble sweep: %s had no checkpoint; moved to %s and started again\n", name.c_str(), aside.c_str());
  }
  return true;
}

void run_or_resume(RunOptions run, const std::string& name, const std::string& backend, bool quiet) {
  run.quiet = quiet;
  if (!prepare_point(run, name, quiet)) return;
  if (!quiet) std::fprintf(stderr, "tumble sweep: run %s%s\n", name.c_str(), run.resume ? " (resuming)" : "");
  run_case(run, backend);
}

// The command line of a worker for one point (after the global options).
std::vector<std::string> worker_arguments(const RunOptions& run) {
  std::vector<std::string> args = {"run", run.case_path, "--out", run.out_dir};
  for (const auto& o : run.overrides) args.insert(args.end(), {"--set", o});
  if (run.resume) args.push_back("--resume");
  if (run.stop_after_revolutions >= 0) args.insert(args.end(), {"--stop-after", io::csv_number(run.stop_after_revolutions)});
  return args;
}

// The summary of a sweep, one row per finished point, from each run's
// summary.json: summary.csv (full precision, units in the header, run
// directories relative to the sweep folder) and summary.md (the same at 4
// significant digits, for reading); plus what the rate plot needs.
struct SweepSummary {
  std::vector<std::vector<std::string>> rows;  // csv cells
  std::vector<std::vector<std::string>> md_rows;
  std::vector<std::string> header;
  std::vector<double> xs;
  std::vector<analysis::IndexRates> all_rates;
  bool numeric_first = true;  // the first varied parameter's values are all numbers
  int finished = 0, total = 0;
  std::vector<std::pair<std::string, std::string>> missing;  // (point, why) of the points without rates

  static const char* const* index_names() {
    static const char* const names[] = {"full", "axial", "radial"};
    return names;
  }

  explicit SweepSummary(const std::vector<Axis>& axes) {
    for (const auto& a : axes) header.push_back(a.key);
    header.insert(header.end(), {"particles", "revolutions"});
    for (int k = 0; k < 3; ++k) {
      const std::string n = index_names()[k];
      header.insert(header.end(), {"k_" + n + "_per_rev", "k_stderr_" + n, "m0_" + n, "rms_residual_" + n, "points_" + n, "ok_" + n});
    }
    header.insert(header.end(), {"final_lacey_full", "final_lacey_axial", "final_lacey_radial",
                                 "mean_drive_torque_nm", "mean_drive_power_w", "wall_time_s", "run_dir", "messages"});
  }

  void add(const std::vector<Axis>& axes, const std::vector<std::size_t>& index, const std::string& run_dir,
           const std::string& name) {
    const RunPaths paths{run_dir};
    // Runs finished before summary.json existed give their rates only.
    nlohmann::json j = nlohmann::json::object();
    if (file_exists(paths.summary())) {
      try {
        std::ifstream in(paths.summary());
        j = nlohmann::json::parse(in);
      } catch (const std::exception& e) {
        throw InputError("tumble sweep: " + paths.summary() + " cannot be read: " + e.what());
      }
    }
    const analysis::IndexRates r = analysis::read_rates_csv(paths.rates());
    const analysis::RateFit* fits[] = {&r.full, &r.axial, &r.radial};
    std::vector<std::string> row, md;
    for (std::size_t k = 0; k < axes.size(); ++k) {
      row.push_back(axes[k].values[index[k]]);
      md.push_back(axes[k].values[index[k]]);
    }
    const auto number = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : 0.0; };
    const auto g4 = [](double v) {
      char text[32];
      std::snprintf(text, sizeof text, "%.4g", v);
      return std::string(text);
    };
    row.push_back(std::to_string(j.value("particles", 0)));
    row.push_back(io::csv_number(number(j["revolutions"])));
    md.push_back(std::to_string(j.value("particles", 0)));
    std::string messages;
    for (int k = 0; k < 3; ++k) {
      const analysis::RateFit& f = *fits[k];
      row.insert(row.end(), {io::csv_number(f.k), std::isfinite(f.k_stderr) ? io::csv_number(f.k_stderr) : "",
                             io::csv_number(f.m0), io::csv_number(f.rms_residual),
                             std::to_string(f.points), f.ok ? "true" : "false"});
      md.push_back(!f.ok ? "no fit" : std::isfinite(f.k_stderr) ? g4(f.k) + " ± " + g4(f.k_stderr) : g4(f.k));
      if (!f.message.empty()) messages += std::string(messages.empty() ? "" : "; ") + index_names()[k] + ": " + f.message;
    }
    const nlohmann::json& final = j["final"];
    for (const char* n : {"full", "axial", "radial"})
      row.push_back(io::csv_number(final.is_object() ? number(final[n]["lacey"]) : 0.0));
    const nlohmann::json& drive = j["drive"];
    const double torque = drive.is_object() ? number(drive["mean_torque_nm"]) : 0.0;
    const double power = drive.is_object() ? number(drive["mean_power_w"]) : 0.0;
    const double wall = number(j["this_invocation"]["wall_time_s"]);
    row.insert(row.end(), {io::csv_number(torque), io::csv_number(power), io::csv_number(wall), name,
                           io::csv_field(messages)});
    md.insert(md.end(), {g4(torque), g4(power), g4(wall), name});
    rows.push_back(row);
    md_rows.push_back(md);
    try {
      xs.push_back(std::stod(axes[0].values[index[0]]));
    } catch (...) {
      numeric_first = false;
    }
    all_rates.push_back(r);
    ++finished;
  }

  std::string csv() const {
    std::string out;
    for (std::size_t c = 0; c < header.size(); ++c) out += (c ? "," : "") + header[c];
    out += "\n";
    for (const auto& row : rows) {
      for (std::size_t c = 0; c < row.size(); ++c) out += (c ? "," : "") + row[c];
      out += "\n";
    }
    return out;
  }

  std::string markdown(const std::vector<Axis>& axes) const {
    std::vector<std::string> h;
    for (const auto& a : axes) h.push_back(a.key);
    h.insert(h.end(), {"particles", "k full /rev", "k axial /rev", "k radial /rev", "drive torque N m",
                       "drive power W", "wall time s", "run"});
    std::string out = "# tumble sweep summary\n\n|";
    for (const auto& c : h) out += " " + c + " |";
    out += "\n|";
    for (std::size_t c = 0; c < h.size(); ++c) out += " --- |";
    out += "\n";
    for (const auto& row : md_rows) {
      out += "|";
      for (const auto& c : row) out += " " + c + " |";
      out += "\n";
    }
    out += "\nk: fitted mixing rate per revolution (M = 1 - (1 - M0) exp(-k N)), ± its standard error from the "
           "fit alone (successive samples are correlated, so seeds spread more); \"no fit\": the fit failed "
           "(summary.csv has its message). Drive: mean over the samples at full speed.\n";
    if (!missing.empty()) {
      out += "\nNot finished (no rates yet; running the sweep again, or submitting its Slurm script again, resumes "
             "them):\n\n";
      for (const auto& [name, why] : missing) out += "- " + name + ": " + why + "\n";
    }
    return out;
  }

  void write(const std::string& root, const std::vector<Axis>& axes) const {
    io::write_file_atomically(root + "/summary.csv", csv());
    io::write_file_atomically(root + "/summary.md", markdown(axes));
    std::printf("tumble sweep: %d of %d runs finished; summary %s/summary.csv and summary.md\n", finished, total,
                root.c_str());
    for (const auto& [name, why] : missing) std::printf("  not finished: %s (%s)\n", name.c_str(), why.c_str());
    if (finished > 0 && numeric_first && axes.size() == 1) {
      std::string message;
      if (analysis::plot_rate_vs_parameter(xs, all_rates, axes[0].key, root + "/rates.png", "tumble sweep", &message))
        std::printf("  plot: %s/rates.png\n", root.c_str());
      else
        std::printf("  no plot: %s\n", message.c_str());
    }
  }
};

// Advances `index` to the next combination, the first axis fastest; false
// after the last one.
bool next_combination(std::vector<std::size_t>& index, const std::vector<Axis>& axes) {
  std::size_t k = 0;
  while (k < axes.size() && ++index[k] == axes[k].values.size()) index[k++] = 0;
  return k < axes.size();
}

// Why a point has no rates yet, from what its folder holds.
std::string missing_reason(const std::string& run_dir) {
  const RunPaths paths{run_dir};
  if (!file_exists(run_dir)) return "not started";
  if (file_exists(paths.checkpoint())) return "stopped with a checkpoint (--stop-after, a time limit, a failure)";
  return "started, no checkpoint yet";
}

// The summary of the sweep in `root` from what has finished; `why` gives
// the reason for points that failed here.
void write_summary(const SweepOptions& o, const std::vector<Axis>& axes, const std::string& root,
                   const std::map<std::string, std::string>& why) {
  SweepSummary summary(axes);
  std::vector<std::size_t> index(axes.size(), 0);
  do {
    ++summary.total;
    std::string name;
    const RunOptions run = combination_run(o, axes, index, root, name);
    if (file_exists(RunPaths{run.out_dir}.rates())) summary.add(axes, index, run.out_dir, name);
    else summary.missing.push_back({name, why.count(name) ? why.at(name) : missing_reason(run.out_dir)});
  } while (next_combination(index, axes));
  summary.write(root, axes);
}

std::vector<Axis> parse_axes(const SweepOptions& o) {
  std::vector<Axis> axes;
  for (const auto& v : o.vary) axes.push_back(parse_vary(v));
  return axes;
}

int collect_sweep(const SweepOptions& o, const std::vector<Axis>& axes, const std::string& root) {
  write_summary(o, axes, root, {});
  return 0;
}

// --collect DIR with the case and --vary: the summary of that sweep from
// the points finished in DIR, for a folder whose points were run one by one
// (scripts/run-study --jobs) and that has no sweep.json yet; it is written,
// so that a later --collect DIR alone finds it. A sweep.json that defines
// another sweep is refused rather than replaced.
int collect_given_sweep(SweepOptions o, const std::string& root) {
  o.out_dir = root;
  const std::vector<Axis> axes = parse_axes(o);  // a malformed --vary refused before anything is written
  if (file_exists(root + "/sweep.json")) {
    const SweepOptions kept = read_definition(root);
    const std::string given = std::filesystem::absolute(o.case_path).string();
    if (kept.case_path != given || kept.vary != o.vary || kept.overrides != o.overrides)
      throw InputError("tumble sweep --collect " + root + ": its sweep.json defines another sweep (case " +
                       kept.case_path + ", " + std::to_string(kept.vary.size()) + " --vary, " +
                       std::to_string(kept.overrides.size()) +
                       " --set); collect it with --collect DIR alone, or give the same case, --vary and --set");
  } else {
    write_definition(o, root);
  }
  return collect_sweep(o, axes, root);
}

// --slurm: the job-array script, one task per point not yet finished or
// not; a finished point's task exits at once (the script checks DONE).
int emit_slurm(const SweepOptions& o, const std::vector<Axis>& axes, const std::string& root, const CommonOptions& common) {
  std::vector<SlurmPoint> points;
  std::vector<std::size_t> index(axes.size(), 0);
  do {
    std::string name;
    RunOptions run = combination_run(o, axes, index, root, name);
    run.case_path = std::filesystem::absolute(run.case_path).string();
    run.out_dir = std::filesystem::absolute(run.out_dir).string();
    std::vector<std::string> args = worker_arguments(run);
    args.push_back("--quiet");
    points.push_back({name, args});
  } while (next_combination(index, axes));
  const std::string abs_root = std::filesystem::absolute(root).string();
  const std::string script = abs_root + "/sweep.slurm";
  // The tasks work in this folder, so relative paths of --set values
  // (grid.cache_dir, ...) mean what they mean here.
  io::write_file_atomically(script, slurm_script(this_executable(), common.backend, abs_root,
                                                 std::filesystem::current_path().string(), points, o.slurm_options));
  std::printf("tumble sweep: Slurm job array of %zu point(s) in %s\n  submit:  sbatch %s\n  collect: tumble sweep --collect %s\n",
              points.size(), script.c_str(), script.c_str(), abs_root.c_str());
  if (!o.submit) return 0;
  const std::string command = "sbatch " + shell_word(script);
  std::fflush(stdout);
  const int rc = std::system(command.c_str());
  if (rc != 0)
    throw RunAborted("`" + command + "` failed (exit status " + std::to_string(rc) +
                     "); the script is written, submit it by hand");
  return 0;
}

// A value that goes into an #SBATCH line must be one word: a blank or a
// line break would end the directive or start another.
void check_slurm_word(const std::string& option, const std::string& value) {
  if (value.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.:,+=@") != std::string::npos)
    throw InputError("tumble sweep " + option + " '" + value + "': one word of letters, digits and _-.:,+=@");
}

int run_sweep(const CommonOptions& common) {
  if (!sweep_options.collect_dir.empty()) {
    const auto& c = sweep_options;
    if (c.slurm || !c.out_dir.empty())
      throw InputError("tumble sweep --collect DIR: not with --slurm or --out (DIR is the sweep's folder)");
    if (c.case_path.empty() && c.vary.empty() && c.overrides.empty()) {
      const SweepOptions kept = read_definition(c.collect_dir);
      return collect_sweep(kept, parse_axes(kept), c.collect_dir);
    }
    if (c.case_path.empty() || c.vary.empty())
      throw InputError("tumble sweep --collect DIR: give the case and --vary together, or neither (then DIR/sweep.json "
                       "holds them)");
    return collect_given_sweep(c, c.collect_dir);
  }
  const auto& o = sweep_options;
  if (o.case_path.empty()) throw InputError("tumble sweep: give the case file (or --collect DIR)");
  if (o.submit && !o.slurm) throw InputError("tumble sweep: --submit goes with --slurm");
  const std::vector<Axis> axes = parse_axes(o);
  if (axes.empty()) throw InputError("tumble sweep: give at least one --vary key=v1,v2,...");
  const std::string root = o.out_dir.empty() ? default_run_directory(o.case_path) + "-sweep" : o.out_dir;

  // Every point's case is read and checked before the first run starts,
  // and every finished point is compared with what it would run now: a bad
  // value or a changed sweep is reported at once, not after hours of runs.
  std::vector<std::size_t> index(axes.size(), 0);
  do {
    std::string name;
    const RunOptions run = combination_run(o, axes, index, root, name);
    config::CaseConfig now;
    try {
      now = config::read_case(run.case_path, run.overrides);
    } catch (const InputError& e) {
      throw InputError("tumble sweep: point " + name + ": " + e.what() + "; nothing was run");
    }
    if (file_exists(RunPaths{run.out_dir}.done_marker())) check_finished_point(RunPaths{run.out_dir}, name, now);
  } while (next_combination(index, axes));

  if (o.slurm) {
    check_slurm_word("--slurm-time", o.slurm_options.time_limit);
    check_slurm_word("--slurm-partition", o.slurm_options.partition);
    check_slurm_word("--slurm-account", o.slurm_options.account);
    make_directories(root);
    write_definition(o, root);
    return emit_slurm(o, axes, root, common);
  }
  const bool workers = o.jobs > 1 || !o.devices.empty();
  std::vector<WorkerSlot> slots;
  if (workers) {
    const int cores = common.threads > 0 ? common.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    slots = make_worker_slots(common.backend, o.jobs, cores, o.devices);  // refused here, before anything is made
  }
  make_directories(root);
  write_definition(o, root);
  std::map<std::string, std::string> why;
  std::vector<std::string> failures;
  if (workers) {
    // Separate processes, up to --jobs at once (app/sweep_workers). Ctrl-C
    // or SIGTERM stops the launching and lets the running points
    // checkpoint; the summary is still written.
    const InterruptGuard guard;
    if (!common.quiet)
      std::fprintf(stderr, "tumble sweep: %zu worker(s) on %s, each on %s\n", slots.size(), common.backend.c_str(),
                   slots[0].label.c_str());
    std::vector<WorkerJob> jobs;
    do {
      std::string name;
      RunOptions run = combination_run(o, axes, index, root, name);
      if (prepare_point(run, name, common.quiet))
        jobs.push_back({name + (run.resume ? " (resuming)" : ""), worker_arguments(run), root + "/" + name + ".log"});
    } while (next_combination(index, axes));
    for (const WorkerResult& r : run_workers(jobs, slots, common.quiet))
      if (!r.ok) {
        const std::string point = r.name.substr(0, r.name.find(" (resuming)"));
        why[point] = r.reason;
        failures.push_back(point + " (" + r.reason + ")");
      }
  } else {
    do {
      std::string name;
      const RunOptions run = combination_run(o, axes, index, root, name);
      run_or_resume(run, name, common.backend, common.quiet);
      stop_run_log();  // the sweep's own lines stay out of the point's run.log
    } while (next_combination(index, axes));
  }
  write_summary(o, axes, root, why);
  if (!failures.empty()) {
    std::string list;
    for (const auto& f : failures) list += (list.empty() ? "" : "; ") + f;
    throw RunAborted(std::to_string(failures.size()) + " point(s) of the sweep " +
                     (interrupted() ? "stopped or failed" : "failed") + ": " + list +
                     ". The finished ones are in the summary; the same command resumes the others from their "
                     "checkpoints");
  }
  return 0;
}
}  // namespace

Command register_sweep(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "run a case for every combination of varied values (resumable)");
  cmd->add_option("case", sweep_options.case_path, "case file (TOML); not with --collect")->check(CLI::ExistingFile);
  cmd->add_option("--vary", sweep_options.vary, "key=v1,v2,... (repeatable); at least one, except with --collect");
  cmd->add_option("--set", sweep_options.overrides, "override a case value for every run");
  cmd->add_option("--out", sweep_options.out_dir, "sweep directory (default runs/<case name>-sweep)");
  cmd->add_option("--stop-after", sweep_options.stop_after, "stop each run after this many revolutions (testing)");
  cmd->add_option("--jobs", sweep_options.jobs,
                  "run up to this many points at once, as separate processes: on the CPU the threads (--threads, "
                  "default all cores) divided evenly between them, with CUDA one GPU each")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--devices", sweep_options.devices, "GPUs for the workers with --backend cuda, e.g. 0,1 (default: all visible)")
      ->delimiter(',');
  cmd->add_flag("--slurm", sweep_options.slurm,
                "write a Slurm job-array script (<out>/sweep.slurm, one task per point) instead of running");
  cmd->add_flag("--submit", sweep_options.submit, "with --slurm: submit the script with sbatch");
  cmd->add_option("--slurm-time", sweep_options.slurm_options.time_limit, "time limit of each array task (sbatch --time)")
      ->capture_default_str();
  cmd->add_option("--slurm-partition", sweep_options.slurm_options.partition, "partition (default: the cluster's)");
  cmd->add_option("--slurm-account", sweep_options.slurm_options.account, "account (default: the user's)");
  cmd->add_option("--slurm-cpus", sweep_options.slurm_options.cpus_per_task,
                  "CPUs per task, also the task's --threads (default 4; 1 with --backend cuda)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--slurm-gpus", sweep_options.slurm_options.gpus_per_task,
                  "GPUs per task (--gres=gpu:N; default 1 with --backend cuda, else 0)")
      ->check(CLI::Range(0, 64));
  cmd->add_option("--slurm-max-parallel", sweep_options.slurm_options.max_parallel,
                  "at most this many tasks at once (--array=...%N; default no limit)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--collect", sweep_options.collect_dir,
                  "only write the summary (table and plot) of the sweep in this folder from the points that finished; "
                  "with the case, --vary and --set: of that sweep (its sweep.json written if absent)")
      ->check(CLI::ExistingDirectory);
  return {cmd, run_sweep};
}

}  // namespace tumble::app

// app/cmd_sweep: `tumble sweep CASE --vary key=v1,v2,...` runs every
// combination of the varied values, one run directory each, and writes a
// summary table and a plot of the mixing rates against the first varied
// parameter. Re-running the same command resumes: finished runs (DONE) are
// skipped, checkpointed ones continue, and an incomplete directory without a
// checkpoint is set aside (renamed, never deleted) and started again.
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <sstream>

#include "analysis/plots.hpp"
#include "analysis/time_series.hpp"
#include "app/commands.hpp"
#include "app/run_directory.hpp"
#include "app/run_options.hpp"
#include "config/case_diff.hpp"
#include "config/case_file.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace tumble::app {
namespace {

struct SweepOptions {
  std::string case_path;
  std::vector<std::string> vary;
  std::vector<std::string> overrides;
  std::string out_dir;
  double stop_after = -1;
} sweep_options;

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

// The finished run of a point must have run what the point asks for now.
void check_finished_point(const RunPaths& paths, const std::string& name, const config::CaseConfig& now) {
  if (!file_exists(paths.case_copy()))
    throw InputError("tumble sweep: point " + name + " is marked finished but " + paths.case_copy() +
                     " is missing; move " + paths.dir + " away to run it again");
  const std::string changed = config::case_differences(config::read_case(paths.case_copy()).text, now.text);
  if (!changed.empty())
    throw InputError("tumble sweep: point " + name + " finished earlier with a different case (" + changed +
                     "); nothing was run. Give a new --out for the changed sweep, or move " + paths.dir +
                     " away to run that point again");
}

// Skips a finished run, resumes a checkpointed one, sets an incomplete one
// aside and starts it again. A finished run is skipped only if it ran the
// case this point would run now (`now`, resolved); otherwise the sweep
// stops with what differs, before anything is run or overwritten.
void run_or_resume(RunOptions run, const std::string& name, const config::CaseConfig& now, const std::string& backend) {
  const RunPaths paths{run.out_dir};
  if (file_exists(paths.done_marker())) {
    check_finished_point(paths, name, now);
    std::fprintf(stderr, "tumble sweep: %s finished earlier, skipped (same case)\n", name.c_str());
    return;
  }
  if (file_exists(paths.checkpoint())) {
    run.resume = true;
  } else if (file_exists(run.out_dir)) {
    const std::string aside = run.out_dir + ".incomplete-" + std::to_string(std::time(nullptr));
    std::filesystem::rename(run.out_dir, aside);
    std::fprintf(stderr, "tumble sweep: %s had no checkpoint; moved to %s and started again\n", name.c_str(), aside.c_str());
  }
  std::fprintf(stderr, "tumble sweep: run %s%s\n", name.c_str(), run.resume ? " (resuming)" : "");
  run_case(run, backend);
}

// The summary table and what the rate plot needs, one finished run at a time.
struct SweepSummary {
  std::ostringstream table;
  std::vector<double> xs;
  std::vector<analysis::IndexRates> all_rates;
  bool numeric_first = true;  // the first varied parameter's values are all numbers
  int finished = 0, total = 0;

  explicit SweepSummary(const std::vector<Axis>& axes) {
    for (const auto& a : axes) table << a.key << ",";
    table << "k_full,k_axial,k_radial,m0_full,m0_axial,m0_radial,run_dir\n";
  }

  void add(const std::vector<Axis>& axes, const std::vector<std::size_t>& index, const std::string& run_dir) {
    const analysis::IndexRates r = analysis::read_rates_csv(RunPaths{run_dir}.rates());
    for (std::size_t k = 0; k < axes.size(); ++k) table << axes[k].values[index[k]] << ",";
    table << r.full.k << "," << r.axial.k << "," << r.radial.k << "," << r.full.m0 << "," << r.axial.m0 << ","
          << r.radial.m0 << "," << run_dir << "\n";
    try {
      xs.push_back(std::stod(axes[0].values[index[0]]));
    } catch (...) {
      numeric_first = false;
    }
    all_rates.push_back(r);
    ++finished;
  }

  void write(const std::string& root, const std::vector<Axis>& axes) const {
    io::write_file_atomically(root + "/summary.csv", table.str());
    std::printf("tumble sweep: %d of %d runs finished; summary %s/summary.csv\n", finished, total, root.c_str());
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

int run_sweep(const CommonOptions& common) {
  const auto& o = sweep_options;
  std::vector<Axis> axes;
  for (const auto& v : o.vary) axes.push_back(parse_vary(v));
  if (axes.empty()) throw InputError("tumble sweep: give at least one --vary key=v1,v2,...");
  const std::string root = o.out_dir.empty() ? default_run_directory(o.case_path) + "-sweep" : o.out_dir;

  // Every point's case is read and checked before the first run starts,
  // and every finished point is compared with what it would run now: a bad
  // value or a changed sweep is reported at once, not after hours of runs.
  std::vector<std::size_t> index(axes.size(), 0);
  std::vector<config::CaseConfig> cases;
  do {
    std::string name;
    const RunOptions run = combination_run(o, axes, index, root, name);
    try {
      cases.push_back(config::read_case(run.case_path, run.overrides));
    } catch (const InputError& e) {
      throw InputError("tumble sweep: point " + name + ": " + e.what() + "; nothing was run");
    }
    if (file_exists(RunPaths{run.out_dir}.done_marker())) check_finished_point(RunPaths{run.out_dir}, name, cases.back());
  } while (next_combination(index, axes));

  make_directories(root);
  SweepSummary summary(axes);
  std::size_t point = 0;
  do {
    ++summary.total;
    std::string name;
    const RunOptions run = combination_run(o, axes, index, root, name);
    run_or_resume(run, name, cases[point++], common.backend);
    if (file_exists(RunPaths{run.out_dir}.rates())) summary.add(axes, index, run.out_dir);
  } while (next_combination(index, axes));
  summary.write(root, axes);
  return 0;
}
}  // namespace

Command register_sweep(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "run a case for every combination of varied values (resumable)");
  cmd->add_option("case", sweep_options.case_path, "case file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--vary", sweep_options.vary, "key=v1,v2,... (repeatable)")->required();
  cmd->add_option("--set", sweep_options.overrides, "override a case value for every run");
  cmd->add_option("--out", sweep_options.out_dir, "sweep directory (default runs/<case name>-sweep)");
  cmd->add_option("--stop-after", sweep_options.stop_after, "stop each run after this many revolutions (testing)");
  return {cmd, run_sweep};
}

}  // namespace tumble::app

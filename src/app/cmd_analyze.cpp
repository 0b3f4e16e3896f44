// app/cmd_analyze: `tumble analyze RUN_DIR` recomputes the mixing indices
// from a run's snapshots (body-frame positions and species), e.g. with
// another cell size, and writes them into RUN_DIR/analysis/ or --out (never
// over the run's own results, and over an earlier analysis only with
// --overwrite).
#include <cstdio>

#include "analysis/mixing_rate.hpp"
#include "analysis/plots.hpp"
#include "analysis/time_series.hpp"
#include "app/blender_setup.hpp"
#include "app/cli_checks.hpp"
#include "app/commands.hpp"
#include "app/run_directory.hpp"
#include "config/case_file.hpp"
#include "core/error.hpp"
#include "io/snapshots.hpp"

namespace tumble::app {
namespace {
struct AnalyzeOptions {
  std::string run_dir;
  double cell_size = 0;
  int min_particles = 0;
  std::string out_dir;  // default RUN_DIR/analysis
  bool overwrite = false;
} analyze_options;

int run_analyze() {
  const auto& o = analyze_options;
  const RunPaths paths{o.run_dir};
  if (!file_exists(paths.case_copy())) throw InputError(o.run_dir + ": not a tumble run directory (no case.toml)");
  const std::string out = o.out_dir.empty() ? o.run_dir + "/analysis" : o.out_dir;
  // Refused before any work: an earlier analysis is a user's result too.
  for (const char* name : {"mixing.csv", "rates.csv"})
    if (!o.overwrite && file_exists(out + "/" + name))
      throw InputError(out + "/" + name + " exists (an earlier tumble analyze); give --overwrite to replace it, or "
                       "--out for another folder");
  const config::CaseConfig c = read_run_case(paths);
  if (!c.blender) throw InputError(paths.case_copy() + ": not a blender case");
  AnalysisFrame frame = analysis_frame(c);
  if (o.cell_size > 0) frame.cell_size = o.cell_size;
  if (o.min_particles > 0) frame.min_particles = o.min_particles;
  const auto files = io::list_snapshot_frames(paths.snapshots());
  if (files.empty()) throw InputError(paths.snapshots() + ": no snapshots to analyse");
  std::vector<analysis::MixingSample> samples;
  for (const auto& f : files) {
    const io::SnapshotFrame s = io::read_snapshot(f);
    std::vector<std::array<double, 3>> body(s.n);
    for (std::size_t i = 0; i < s.n; ++i) body[i] = {s.position_body[3 * i], s.position_body[3 * i + 1], s.position_body[3 * i + 2]};
    samples.push_back(mixing_sample(body, s.species, frame, s.revolutions, s.time));
  }
  make_directories(out);
  analysis::write_time_series_csv(out + "/mixing.csv", samples);
  const analysis::IndexRates rates = analysis::fit_index_rates(samples);
  analysis::write_rates_csv(out + "/rates.csv", rates);
  std::string message;
  const bool plotted = analysis::plot_mixing_curves(samples, out + "/mixing.png", "tumble analyze: " + o.run_dir, &message, rates);
  std::printf("%zu snapshots analysed with %.4g m cells (min %d particles)\n", files.size(), frame.cell_size,
              frame.min_particles);
  std::printf("mixing rate k per revolution: full %s, axial %s, radial %s\n", analysis::rate_summary(rates.full).c_str(),
              analysis::rate_summary(rates.axial).c_str(), analysis::rate_summary(rates.radial).c_str());
  std::printf("written: %s/mixing.csv, %s/rates.csv%s\n", out.c_str(), out.c_str(),
              plotted ? (", " + out + "/mixing.png").c_str() : (" (no plot: " + message + ")").c_str());
  return 0;
}
}  // namespace

Command register_analyze(CLI::App& app) {
  auto* cmd = app.add_subcommand("analyze", "recompute mixing indices of a run from its snapshots");
  cmd->add_option("run_dir", analyze_options.run_dir, "run directory")->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--cell-size", analyze_options.cell_size, "sampling cell size, m (default: the case's)")->check(positive_number());
  cmd->add_option("--min-particles", analyze_options.min_particles, "cells with fewer particles are skipped")->check(positive_number());
  cmd->add_option("--out", analyze_options.out_dir, "folder for mixing.csv, rates.csv, mixing.png (default RUN_DIR/analysis)");
  cmd->add_flag("--overwrite", analyze_options.overwrite, "replace the files of an earlier analysis in that folder");
  return {cmd, [](const CommonOptions&) { return run_analyze(); }};
}

}  // namespace tumble::app

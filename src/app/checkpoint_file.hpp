// app/checkpoint_file: a Simulation checkpoint plus the run's own progress
// (phase, rotation start, species assignment) as an HDF5 array bundle
// (io/array_bundle). Restarting from it continues bitwise (same backend and
// thread count), because it holds the neighbour list exactly as built.
#pragma once
#include <string>

#include "integration/checkpoint_data.hpp"

namespace tumble::app {

struct RunProgress {
  std::string phase;           // "settled" or "rotating"
  double rotation_start = 0;   // s, absolute simulation time
  std::string case_text;       // the resolved case the run was started with
  std::string backend;
  // The mixing time series up to the checkpoint, as the text of mixing.csv
  // then, so that a resumed run rewrites that file byte for byte and takes
  // no sample twice. Absent (has_mixing false) in checkpoints written
  // before 2026-12-15.
  std::string mixing_csv;
  bool has_mixing = false;
  std::string drive_csv;  // drive.csv likewise
  bool has_drive = false;
};

void write_checkpoint(const std::string& path, const SimulationCheckpoint& c, const RunProgress& progress);
SimulationCheckpoint read_checkpoint(const std::string& path, RunProgress& progress);
// The simulated time a checkpoint was written at, from its attributes alone
// (no array is read). InputError naming the file when it cannot be read.
double checkpoint_time(const std::string& path);

}  // namespace tumble::app

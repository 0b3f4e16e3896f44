// app/run_options: what `tumble run` (and each run of `tumble sweep`) is asked to do.
#pragma once
#include <string>
#include <vector>

namespace tumble::app {

struct RunOptions {
  std::string case_path;
  std::vector<std::string> overrides;  // --set key=value
  std::string out_dir;                 // --out (default runs/<case name>)
  bool resume = false;                 // --resume from <out>/checkpoint.h5
  std::string settled_from;            // --from-settled FILE: skip filling and settling
  double stop_after_revolutions = -1;  // --stop-after N: checkpoint and stop (tests, CI)
  bool quiet = false;
};

// Runs one case on the backend chosen in `backend`; returns the exit code.
int run_case(const RunOptions& options, const std::string& backend);

}  // namespace tumble::app

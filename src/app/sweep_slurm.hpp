// app/sweep_slurm: `tumble sweep ... --slurm` writes a Slurm batch script
// for a job array, one array task per point, each running the same
// `tumble run` as `tumble sweep` would (resuming from a checkpoint when one
// is there, skipping a finished point), so that a sweep runs on a cluster
// and `tumble sweep --collect DIR` builds its summary from what finished.
// Nothing cluster-specific is built in: partition, account, time limit,
// CPUs and GPUs per task are options.
#pragma once
#include <string>
#include <vector>

namespace tumble::app {

struct SlurmOptions {
  std::string time_limit = "24:00:00";  // --time of each array task
  std::string partition;                // empty: the cluster's default
  std::string account;                  // empty: the user's default
  int cpus_per_task = 0;                // 0: 1 with CUDA, else 4
  int gpus_per_task = -1;               // -1: 1 with CUDA, else 0
  int max_parallel = 0;                 // --array=...%N; 0: no limit
};

// One array task: its point's name (folder under the sweep directory) and
// the arguments after `tumble <global options>` (run CASE --out ... --set ...).
struct SlurmPoint {
  std::string name;
  std::vector<std::string> args;
};

// The text of the batch script. `tumble` is this executable's absolute
// path; `backend` the Kokkos backend the tasks use; `root` the sweep folder;
// `workdir` the folder the tasks work in (the one the sweep was written from).
std::string slurm_script(const std::string& tumble, const std::string& backend, const std::string& root,
                         const std::string& workdir, const std::vector<SlurmPoint>& points, const SlurmOptions& o);

// One word as a shell reads it back (quoted when it must be).
std::string shell_word(const std::string& w);

}  // namespace tumble::app

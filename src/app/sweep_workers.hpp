// app/sweep_workers: `tumble sweep --jobs N` runs its points as separate
// `tumble run` processes, up to N at once, each in a slot of its own (its
// share of the CPU threads, or its own GPU). Separate processes, not
// threads: each point then has its own Kokkos instance and device, a
// crashed or killed point cannot take the others down, and a point resumes
// from its checkpoint exactly as a lone `tumble run --resume` does.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace tumble::app {

// What a worker runs in: global options for its command line (--backend,
// --threads) and environment variables (CUDA_VISIBLE_DEVICES), and how it
// is described in messages ("1 thread", "GPU 1").
struct WorkerSlot {
  std::vector<std::string> global_args;
  std::vector<std::pair<std::string, std::string>> env;
  std::string label;
};

// One point: the `tumble` arguments after the global ones (run CASE --out
// ...), and the file that receives its stdout and stderr.
struct WorkerJob {
  std::string name;
  std::vector<std::string> args;
  std::string log_path;
};

// This executable's absolute path (/proc/self/exe), for the workers and
// the Slurm script.
std::string this_executable();

struct WorkerResult {
  std::string name;
  bool ok = false;
  std::string reason;  // when not ok: "exit code 2: <last line of its log>" or "killed by signal 9 (SIGKILL)"
};

// The slots for `jobs` workers of `backend`: on a GPU one device each
// (`devices`, or every visible GPU when empty; at most one worker per GPU),
// on the CPU backends the `cores` threads divided evenly (at least one
// each, never more threads in all than cores). Throws InputError when no
// slot can be made (no GPU visible, a device number out of range).
std::vector<WorkerSlot> make_worker_slots(const std::string& backend, int jobs, int cores, const std::vector<int>& devices);

// Runs every job, at most one per slot at a time, in order; returns their
// results in the order of `jobs`. A failed or killed worker does not stop
// the others. On SIGINT/SIGTERM (app/interrupt) no new job starts, the
// running ones are sent SIGTERM (they checkpoint and stop) and waited for;
// the jobs never started are reported as "not started (interrupted)".
// `quiet`: no line per started or finished worker (failures are printed).
std::vector<WorkerResult> run_workers(const std::vector<WorkerJob>& jobs, const std::vector<WorkerSlot>& slots,
                                      bool quiet);

}  // namespace tumble::app

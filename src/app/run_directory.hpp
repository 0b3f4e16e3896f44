// app/run_directory: where a run's files go. A new run never writes into an
// existing non-empty directory (a user's earlier results are never touched);
// --resume requires the directory and its checkpoint, settled bed or case.
#pragma once
#include <string>
#include <vector>

#include "config/case_file.hpp"

namespace tumble::app {

struct RunPaths {
  std::string dir;
  std::string checkpoint() const { return dir + "/checkpoint.h5"; }
  std::string settled() const { return dir + "/settled.h5"; }
  std::string case_copy() const { return dir + "/case.toml"; }
  // One line: the absolute directory of the case file the run was started
  // from, where the relative file names of case.toml (mesh files) resolve.
  std::string case_origin() const { return dir + "/case_origin.txt"; }
  std::string mixing() const { return dir + "/mixing.csv"; }
  std::string drive() const { return dir + "/drive.csv"; }
  std::string rates() const { return dir + "/rates.csv"; }
  std::string curves() const { return dir + "/mixing.png"; }
  std::string snapshots() const { return dir + "/snapshots"; }
  std::string pictures() const { return dir + "/pictures"; }
  std::string done_marker() const { return dir + "/DONE"; }
  std::string summary() const { return dir + "/summary.json"; }
  std::string log() const { return dir + "/run.log"; }
};

// Throws InputError when a new run would write into an existing non-empty
// directory, or a resumed run finds none of its checkpoint, settled bed and
// case.toml.
RunPaths prepare_run_directory(const std::string& dir, bool resume);

// An exclusive lock on a run directory (flock on DIR/.lock), held while the
// object lives and released by the system when the process ends however it
// ends: two tumble processes never write into one run directory. Throws
// InputError naming the directory when another process holds it.
class RunLock {
 public:
  explicit RunLock(const std::string& dir);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

 private:
  int fd_ = -1;
};

// Removes the temporary files (NAME.tmp-PID, io/atomic_file) that a killed
// process left in a run directory and its sub-folders. Call with the
// directory's RunLock held: then no live process is writing them.
void remove_stale_temporaries(const std::string& dir);

// Writes case.toml (the run's case text) and case_origin.txt (its
// resource_dir, made absolute) into the run directory.
void write_run_case(const RunPaths& paths, const config::CaseConfig& c);

// The run's case.toml read back with `overrides`, its relative file names
// resolved where the original case was (case_origin.txt; a run directory
// without it, from before 2026-12-17, resolves them in the run directory).
config::CaseConfig read_run_case(const RunPaths& paths, const std::vector<std::string>& overrides = {});

bool file_exists(const std::string& path);
void make_directories(const std::string& path);
std::string default_run_directory(const std::string& case_path);

}  // namespace tumble::app

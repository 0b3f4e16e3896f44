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
  // The content hash of every mesh file the case reads (docs/output-files.md),
  // written with case.toml for a case that reads any.
  std::string mesh_record() const { return dir + "/meshes.txt"; }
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
// resource_dir, made absolute) into the run directory, and meshes.txt
// (write_mesh_record) when the case reads mesh files.
void write_run_case(const RunPaths& paths, const config::CaseConfig& c);

// One mesh file a case reads: the case key that names it ("[vessel] mesh",
// "[[body]] #i mesh"), the file as the case resolves it (made absolute) and
// the FNV-1a 64 hash of its bytes (geometry::file_content_hash, the grid
// cache's hash), as read with the case.
struct MeshFileRecord {
  std::string key;
  std::string path;
  std::string hash;
};
std::vector<MeshFileRecord> case_mesh_files(const config::CaseConfig& c);

// Writes meshes.txt: one line per mesh file of `c`, "key<TAB>hash<TAB>path",
// after a comment line. Nothing for a case without mesh files.
void write_mesh_record(const RunPaths& paths, const config::CaseConfig& c);

// --resume, and a sweep's finished point: every mesh file the run's
// meshes.txt names must still hold the bytes the run was started with.
// Throws InputError starting with `who`, naming the file and its key, and
// ending with `how` (how to go on), when one is missing, unreadable or
// changed; a damaged record is refused the same way. False (nothing
// checked) when the run directory has no meshes.txt: a run of a case
// without meshes, or one started before the record existed (2026-12-18).
inline const char* const kResumeMeshAdvice =
    "restore the file the run was started with (the run's grids and bed were made from it), "
    "or start a new run (another --out) with the mesh as it is now";
bool check_mesh_record(const RunPaths& paths, const std::string& who = "--resume",
                       const std::string& how = kResumeMeshAdvice);

// The run's case.toml read back with `overrides`, its relative file names
// resolved where the original case was (case_origin.txt; a run directory
// without it, from before 2026-12-17, resolves them in the run directory).
config::CaseConfig read_run_case(const RunPaths& paths, const std::vector<std::string>& overrides = {});

bool file_exists(const std::string& path);
void make_directories(const std::string& path);
std::string default_run_directory(const std::string& case_path);

}  // namespace tumble::app

#include "app/run_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>

#include "core/error.hpp"
#include "geometry/mesh_vessel.hpp"
#include "io/atomic_file.hpp"

namespace tumble::app {

namespace fs = std::filesystem;

bool file_exists(const std::string& path) { return fs::exists(path); }

void write_run_case(const RunPaths& paths, const config::CaseConfig& c) {
  // Why: case.toml keeps the case's text as written, mesh = "bin.stl"
  // included, so that a resume compares like with like; read back from
  // the run directory, that name must still find the file beside the
  // original case, not beside the copy.
  const fs::path origin = c.resource_dir.empty() ? fs::path(".") : fs::path(c.resource_dir);
  io::write_file_atomically(paths.case_origin(), fs::absolute(origin).lexically_normal().string() + "\n");
  io::write_file_atomically(paths.case_copy(), c.text);
  write_mesh_record(paths, c);
}

std::vector<MeshFileRecord> case_mesh_files(const config::CaseConfig& c) {
  std::vector<MeshFileRecord> files;
  if (!c.blender) return files;
  const auto record = [&](const std::string& key, const geometry::MeshVesselParams& m) {
    files.push_back({key, fs::absolute(m.path).lexically_normal().string(), m.content_hash});
  };
  if (const auto* m = std::get_if<geometry::MeshVesselParams>(&c.blender->vessel)) record("[vessel] mesh", *m);
  for (std::size_t i = 0; i < c.blender->bodies.size(); ++i)
    record("[[body]] #" + std::to_string(i) + " mesh", c.blender->bodies[i].mesh);
  return files;
}

namespace {

const char* const kMeshRecordHeader = "# tumble mesh files 1: case key, FNV-1a 64 of the file's bytes, file (tab-separated)";

}  // namespace

void write_mesh_record(const RunPaths& paths, const config::CaseConfig& c) {
  const std::vector<MeshFileRecord> files = case_mesh_files(c);
  if (files.empty()) return;
  std::string text = std::string(kMeshRecordHeader) + "\n";
  for (const MeshFileRecord& f : files) text += f.key + "\t" + f.hash + "\t" + f.path + "\n";
  io::write_file_atomically(paths.mesh_record(), text);
}

bool check_mesh_record(const RunPaths& paths, const std::string& who, const std::string& how) {
  const std::string record = paths.mesh_record();
  if (!file_exists(record)) return false;
  std::ifstream in(record);
  if (!in) throw InputError(who + ": " + record + " cannot be read");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    const std::size_t a = line.find('\t'), b = a == std::string::npos ? a : line.find('\t', a + 1);
    if (b == std::string::npos || b + 1 >= line.size())
      throw InputError(who + ": " + record + ":" + std::to_string(number) +
                       ": not a line 'key<TAB>hash<TAB>file' (damaged?); the mesh files cannot be checked");
    const std::string key = line.substr(0, a), hash = line.substr(a + 1, b - a - 1), file = line.substr(b + 1);
    const std::string what = "the mesh file " + file + " (" + key + " of the run's case " + paths.case_copy() + ")";
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
      throw InputError(who + ": " + what + " is missing; the run in " + paths.dir + " was made with it (" + record +
                       " records its content): " + how);
    std::string now;
    try {
      now = geometry::file_content_hash(file);
    } catch (const InputError& e) {
      throw InputError(who + ": " + what + ": " + e.what() + ": " + how);
    }
    if (now != hash)
      throw InputError(who + ": " + what + " has changed since the run in " + paths.dir +
                       " was started (its content hash, FNV-1a 64, is " + now + "; " + record + " recorded " + hash +
                       "): " + how);
  }
  return true;
}

config::CaseConfig read_run_case(const RunPaths& paths, const std::vector<std::string>& overrides) {
  std::string origin;
  if (file_exists(paths.case_origin())) {
    std::ifstream in(paths.case_origin());
    std::getline(in, origin);
  }
  return config::read_case(paths.case_copy(), overrides, origin);
}

void make_directories(const std::string& path) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw InputError("cannot create directory " + path + ": " + ec.message());
}

std::string default_run_directory(const std::string& case_path) {
  return "runs/" + fs::path(case_path).stem().string();
}

RunPaths prepare_run_directory(const std::string& dir, bool resume) {
  RunPaths paths{dir};
  if (resume) {
    if (!fs::exists(paths.checkpoint()) && !fs::exists(paths.settled()) && !fs::exists(paths.case_copy()))
      throw InputError("--resume: no checkpoint " + paths.checkpoint() + ", settled bed or case.toml in " + dir +
                       " (was the run started with this --out?)");
    return paths;
  }
  if (fs::exists(dir) && !(fs::is_directory(dir) && fs::is_empty(dir)))
    throw InputError("output directory " + dir +
                     " already exists and is not empty; nothing was written. Choose another --out, or continue it with --resume");
  make_directories(dir);
  return paths;
}

RunLock::RunLock(const std::string& dir) {
  const std::string path = dir + "/.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError("cannot open the lock file " + path + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    ::close(fd_);
    fd_ = -1;
    if (why == EWOULDBLOCK)
      throw InputError("another tumble process is running in " + dir + " (it holds " + path +
                       "); wait for it to end, or choose another --out");
    throw InputError("cannot lock " + path + ": " + std::strerror(why));
  }
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the lock
}

void remove_stale_temporaries(const std::string& dir) {
  static const std::regex temporary(R"(.*\.tmp-[0-9]+)");
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (it->is_regular_file(ec) && std::regex_match(it->path().filename().string(), temporary))
      fs::remove(it->path(), ec);
  }
}

}  // namespace tumble::app

#include "app/run_directory.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <regex>

#include "core/error.hpp"

namespace tumble::app {

namespace fs = std::filesystem;

bool file_exists(const std::string& path) { return fs::exists(path); }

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

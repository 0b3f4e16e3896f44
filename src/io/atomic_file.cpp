#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "core/error.hpp"

namespace tumble::io {
namespace {

std::string temporary_name(const std::string& path) {
  return path + ".tmp-" + std::to_string(::getpid());
}

// fsync so that the rename cannot reach the disk before the data does; a
// full disk can show only here.
void sync_file(const std::string& path) {
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw OutputError("cannot reopen " + path + ": " + std::strerror(errno));
  const bool synced = ::fsync(fd) == 0;
  const std::string why = synced ? "" : std::strerror(errno);
  ::close(fd);
  if (!synced) throw OutputError("cannot flush " + path + " to disk: " + why);
}

// Fault injection for the interrupt tests (tests/cli/interrupt_resume.py,
// docs/reliability.md): TUMBLE_FAULT_KILL_BEFORE_RENAME=NAME:N makes the
// process kill itself (SIGKILL, as a power cut or the OOM killer would) the
// N-th time a file whose name ends in NAME is complete in its temporary
// and about to be renamed into place: the moment inside a write where a
// non-atomic writer would leave a torn file. Unset in normal use: one
// getenv per process.
void fault_before_rename(const std::string& path) {
  static const std::string spec = [] {
    const char* v = std::getenv("TUMBLE_FAULT_KILL_BEFORE_RENAME");
    return v ? std::string(v) : std::string();
  }();
  if (spec.empty()) return;
  static int seen = 0;
  const std::size_t colon = spec.rfind(':');
  const std::string name = spec.substr(0, colon);
  const int nth = colon == std::string::npos ? 1 : std::atoi(spec.c_str() + colon + 1);
  const std::string_view p(path);
  if (p.size() < name.size() || p.substr(p.size() - name.size()) != name) return;
  if (++seen == nth) ::kill(::getpid(), SIGKILL);
}

}  // namespace

void write_via_temporary(const std::string& path,
                         const std::function<void(const std::string&)>& writer) {
  const std::string tmp = temporary_name(path);
  try {
    writer(tmp);
    sync_file(tmp);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  fault_before_rename(path);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw OutputError("cannot write " + path + ": renaming " + tmp + " failed: " + why);
  }
}

void write_file_atomically(const std::string& path, const std::string& content) {
  write_via_temporary(path, [&](const std::string& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw OutputError("cannot write " + tmp + ": " + std::strerror(errno));
    const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
    const bool closed = std::fclose(f) == 0;
    if (!ok || !closed) throw OutputError("write to " + tmp + " failed: " + std::strerror(errno));
  });
}

}  // namespace tumble::io

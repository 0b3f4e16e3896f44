#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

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

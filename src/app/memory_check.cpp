// app/memory_check: see the header.
#include "app/memory_check.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace tumble::app {

std::size_t available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string key;
    double kib = 0;
    if (fields >> key >> kib && key == "MemAvailable:") return static_cast<std::size_t>(kib * 1024.0);
  }
  return 0;
}

void require_memory(double bytes, const std::string& what, const std::string& fix) {
  const double available = static_cast<double>(available_memory_bytes());
  if (available <= 0 || bytes <= 0.9 * available) return;
  char text[160];
  std::snprintf(text, sizeof text, " needs about %.3g GiB of memory, this machine has %.3g GiB available; ",
                bytes / 1073741824.0, available / 1073741824.0);
  throw InputError(what + text + fix);
}

}  // namespace tumble::app

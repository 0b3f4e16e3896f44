// app/openmp_wait: see the header.
#include "app/openmp_wait.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace tumble::app {
namespace {

// Busy and total jiffies of all CPUs since boot (the "cpu" line of
// /proc/stat); false when it cannot be read.
bool cpu_times(double& busy, double& total) {
  std::ifstream in("/proc/stat");
  std::string line;
  if (!std::getline(in, line)) return false;
  std::istringstream fields(line);
  std::string name;
  fields >> name;
  if (name != "cpu") return false;
  double v[8] = {0, 0, 0, 0, 0, 0, 0, 0};  // user nice system idle iowait irq softirq steal
  for (double& x : v) fields >> x;
  total = 0;
  for (double x : v) total += x;
  busy = total - v[3] - v[4];
  return total > 0;
}

}  // namespace

bool cores_busy_with_other_work() {
  double busy0, total0, busy1, total1;
  if (!cpu_times(busy0, total0)) return false;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (!cpu_times(busy1, total1) || total1 <= total0) return false;
  return (busy1 - busy0) / (total1 - total0) > 0.25;
}

void bound_openmp_spinning(char** argv) {
  if (std::getenv("GOMP_SPINCOUNT") || std::getenv("OMP_WAIT_POLICY")) return;
  if (!cores_busy_with_other_work()) return;
  if (::setenv("GOMP_SPINCOUNT", "10000", 1) != 0) return;
  ::execv("/proc/self/exe", argv);
}

}  // namespace tumble::app

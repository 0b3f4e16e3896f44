// app/openmp_wait: see the header.
#include "app/openmp_wait.hpp"

#include <unistd.h>

#include <cstdlib>

namespace tumble::app {

void bound_openmp_spinning(char** argv) {
  if (std::getenv("GOMP_SPINCOUNT") || std::getenv("OMP_WAIT_POLICY")) return;
  if (::setenv("GOMP_SPINCOUNT", "10000", 1) != 0) return;
  ::execv("/proc/self/exe", argv);
}

}  // namespace tumble::app

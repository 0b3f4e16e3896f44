// app/interrupt: Ctrl-C (SIGINT) or SIGTERM (kill, a batch scheduler's
// time limit, a container stop) during a run. The handler only raises a flag; the run
// loops look at it between step chunks and stop cleanly (final state or
// checkpoint written), which a signal handler itself could not do safely.
#pragma once
#include <string>

namespace tumble::app {

// Installs the handler for SIGINT and SIGTERM for its lifetime and restores
// the previous ones after.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*previous_interrupt_)(int);
  void (*previous_terminate_)(int);
};

// True once SIGINT or SIGTERM arrived while a guard was installed.
bool interrupted();

// printf-style formatting of one number, for the run messages.
std::string format_number(const char* format, double value);

}  // namespace tumble::app

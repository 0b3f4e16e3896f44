#include "app/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace tumble::app {

Progress::Progress(double total, std::string unit)
    : total_(total), unit_(std::move(unit)), terminal_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(double done, const std::string& extra) {
  const auto now = std::chrono::steady_clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = total_ > 0 ? done / total_ : 1.0;
  const bool due = terminal_ ? since_last > 0.5 : (fraction - last_fraction_ >= 0.1 || since_last > 60.0);
  if (!due) return;
  const double left = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "%s%.3g / %.3g %s (%.0f %%), %s, %.0f s elapsed, about %.0f s left%s", terminal_ ? "\r" : "", done,
               total_, unit_.c_str(), 100.0 * fraction, extra.c_str(), elapsed, left, terminal_ ? "   " : "\n");
  std::fflush(stderr);
  last_ = now;
  last_fraction_ = fraction;
  printed_ = true;
}

void Progress::finish() {
  if (terminal_ && printed_) std::fprintf(stderr, "\n");
}

}  // namespace tumble::app

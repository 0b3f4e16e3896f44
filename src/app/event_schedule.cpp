// app/event_schedule: the arithmetic of the event times (see the header).
#include "app/event_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace tumble::app {
namespace {

// The next multiple of `interval` after `now`; 1e300 (never) when switched off.
double next_multiple(double now, double interval) {
  return interval > 0 ? (std::floor(now / interval + 1e-9) + 1.0) * interval : 1e300;
}

}  // namespace

bool is_multiple(double revolutions, double interval) {
  if (!(interval > 0)) return false;
  const double k = revolutions / interval;
  return std::fabs(k - std::round(k)) < 1e-9 * std::max(1.0, k);
}

EventSchedule::EventSchedule(EventIntervals intervals, std::vector<double> pictures, double end)
    : intervals_(intervals), pictures_(std::move(pictures)), end_(end) {}

double EventSchedule::next_after(double now) const {
  double target = std::min({next_multiple(now, intervals_.analysis), next_multiple(now, intervals_.snapshot),
                            next_multiple(now, intervals_.checkpoint), end_});
  for (double p : pictures_)
    if (p > now + 1e-9) target = std::min(target, p);
  return target;
}

bool EventSchedule::checkpoint_due(double revolutions) const {
  return is_multiple(revolutions, intervals_.checkpoint) || finished(revolutions);
}

int EventSchedule::pictures_due(double revolutions) const {
  int due = 0;
  for (double p : pictures_)
    if (std::fabs(p - revolutions) < 1e-6 * std::max(1.0, p)) ++due;
  return due;
}

}  // namespace tumble::app

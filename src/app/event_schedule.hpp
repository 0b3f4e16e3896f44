// app/event_schedule: when a rotating blender run stops to observe, in
// revolutions of the body: every multiple of the analysis, snapshot and
// checkpoint intervals, each picture revolution, and the end. The run steps
// to the next event exactly (app/blender_run), so an event "is due" when the
// revolution count is that multiple up to rounding. Host only, no Kokkos.
#pragma once
#include <vector>

namespace tumble::app {

// True when `revolutions` is a whole multiple of `interval` (> 0) up to a
// relative 1e-9: event times are exact multiples, so the tolerance only
// absorbs rounding. False for an interval <= 0 (event switched off).
bool is_multiple(double revolutions, double interval);

struct EventIntervals {
  double analysis = 0;    // revolutions between mixing samples; <= 0: never
  double snapshot = 0;    // revolutions between snapshot frames; <= 0: never
  double checkpoint = 0;  // revolutions between checkpoints; <= 0: only at the end
};

class EventSchedule {
 public:
  EventSchedule(EventIntervals intervals, std::vector<double> pictures, double end);

  // The first event strictly after `now` (by more than 1e-9 revolutions), at
  // most the end.
  double next_after(double now) const;
  bool finished(double revolutions) const { return revolutions >= end_ - 1e-9; }
  bool analysis_due(double revolutions) const { return is_multiple(revolutions, intervals_.analysis); }
  bool snapshot_due(double revolutions) const { return is_multiple(revolutions, intervals_.snapshot); }
  // At every checkpoint interval and at the end, so a stopped run can resume.
  bool checkpoint_due(double revolutions) const;
  // How many of the picture revolutions fall on `revolutions` (relative 1e-6).
  int pictures_due(double revolutions) const;
  double end() const { return end_; }

 private:
  EventIntervals intervals_;
  std::vector<double> pictures_;
  double end_;
};

}  // namespace tumble::app

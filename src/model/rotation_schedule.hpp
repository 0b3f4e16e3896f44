// model/rotation_schedule: the blender body's rigid rotation about a fixed
// lab axis (start time, linear ramp, final speed), as plain
// data. The Simulation turns the rotating walls with it; the run loop steps
// to revolution counts through angle_at().
#pragma once
#include <cmath>
#include <limits>

#include "core/vec3.hpp"

namespace tumble {

// Rigid rotation of the blender body about a fixed lab axis.
struct RotationSchedule {
  bool enabled = false;
  Vec3 axis{1, 0, 0};   // unit
  Vec3 centre{0, 0, 0};
  double omega = 0.0;      // final angular speed, rad/s
  double ramp_time = 0.0;  // linear ramp from rest
  double start_time = 0.0; // rotation starts here (after settling)

  double speed_at(double t) const {
    if (!enabled || t <= start_time) return 0.0;
    const double s = t - start_time;
    return ramp_time > 0.0 && s < ramp_time ? omega * s / ramp_time : omega;
  }
  double angle_at(double t) const {
    if (!enabled || t <= start_time) return 0.0;
    const double s = t - start_time;
    if (ramp_time > 0.0 && s < ramp_time) return 0.5 * omega * s * s / ramp_time;
    return 0.5 * omega * ramp_time + omega * (s - ramp_time);
  }
  // The first time the body has turned by `angle` (the inverse of angle_at
  // on the rotation); start_time for angle <= 0, infinite when the body
  // never turns (disabled or omega <= 0).
  double time_at_angle(double angle) const {
    if (angle <= 0.0) return start_time;
    if (!enabled || !(omega > 0.0)) return std::numeric_limits<double>::infinity();
    const double ramp_angle = ramp_time > 0.0 ? 0.5 * omega * ramp_time : 0.0;
    if (angle < ramp_angle) return start_time + std::sqrt(2.0 * angle * ramp_time / omega);
    return start_time + ramp_time + (angle - ramp_angle) / omega;
  }
};

}  // namespace tumble

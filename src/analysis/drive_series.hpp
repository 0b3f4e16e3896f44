// analysis/drive_series: the drive of a blender run over time, drive.csv:
// the torque about the rotation axis that the vessel and baffle need to
// keep turning against the bed (Simulation::drive_torque), and the power
// the drive delivers, torque times the body's angular speed. Sampled with
// the mixing indices. Process engineers size motors from this. Host only.
#pragma once
#include <string>
#include <vector>

namespace tumble::analysis {

struct DriveSample {
  double revolutions;
  double time_s;
  double torque_nm;  // about the rotation axis, positive along it
  double power_w;    // torque_nm * omega: > 0 when the drive does work on the bed
};

// "revolutions,time_s,torque_nm,power_w", one row per sample, 17 digits.
std::string format_drive_series(const std::vector<DriveSample>& samples);
// Errors name `label`, the line and the column.
std::vector<DriveSample> parse_drive_series(const std::string& text, const std::string& label);

// Mean and largest magnitude over the samples at or after `from_time_s`
// (the end of the speed ramp); count 0 when there are none.
struct DriveSummary {
  int count = 0;
  double mean_torque_nm = 0, mean_power_w = 0, max_abs_torque_nm = 0;
};
DriveSummary summarise_drive(const std::vector<DriveSample>& samples, double from_time_s);

}  // namespace tumble::analysis

// analysis/drive_series: see the header.
#include "analysis/drive_series.hpp"

#include <algorithm>
#include <cmath>

#include "io/csv_reader.hpp"
#include "io/csv_writer.hpp"

namespace tumble::analysis {

std::string format_drive_series(const std::vector<DriveSample>& samples) {
  std::string out = "revolutions,time_s,torque_nm,power_w\n";
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const DriveSample& s = samples[i];
    const std::string where = "drive sample " + std::to_string(i) + " ";
    out += io::csv_finite_number(s.revolutions, where + "revolutions") + ',' +
           io::csv_finite_number(s.time_s, where + "time_s") + ',' +
           io::csv_finite_number(s.torque_nm, where + "torque_nm") + ',' +
           io::csv_finite_number(s.power_w, where + "power_w") + '\n';
  }
  return out;
}

std::vector<DriveSample> parse_drive_series(const std::string& text, const std::string& label) {
  const io::CsvTable t = io::parse_csv(text, label);
  t.require_columns({"revolutions", "time_s", "torque_nm", "power_w"});
  std::vector<DriveSample> out(t.rows.size());
  for (std::size_t r = 0; r < t.rows.size(); ++r)
    out[r] = {t.finite_number(r, "revolutions"), t.finite_number(r, "time_s"), t.finite_number(r, "torque_nm"),
              t.finite_number(r, "power_w")};
  return out;
}

DriveSummary summarise_drive(const std::vector<DriveSample>& samples, double from_time_s) {
  DriveSummary s;
  for (const DriveSample& d : samples) {
    if (d.time_s < from_time_s) continue;
    ++s.count;
    s.mean_torque_nm += d.torque_nm;
    s.mean_power_w += d.power_w;
    s.max_abs_torque_nm = std::max(s.max_abs_torque_nm, std::abs(d.torque_nm));
  }
  if (s.count > 0) {
    s.mean_torque_nm /= s.count;
    s.mean_power_w /= s.count;
  }
  return s;
}

}  // namespace tumble::analysis

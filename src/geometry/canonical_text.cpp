#include "geometry/canonical_text.hpp"

#include <cstdio>

namespace tumble::geometry {
namespace {

std::string line(const char* key, double v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s=%.17g\n", key, v);
  return buf;
}

std::string line(const char* key, const Eigen::Vector3d& v) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s=%.17g %.17g %.17g\n", key, v.x(), v.y(), v.z());
  return buf;
}

}  // namespace

std::string canonical_text(const ToteParams& p) {
  return line("tote.bin_width", p.bin_width) + line("tote.bin_height", p.bin_height) +
         line("tote.hopper_height", p.hopper_height) + line("tote.outlet_width", p.outlet_width);
}

std::string canonical_text(const BaffleParams& p) {
  return "baffle.n_blades=" + std::to_string(p.n_blades) + "\n" +
         line("baffle.blade_width", p.blade_width) + line("baffle.blade_thickness", p.blade_thickness) +
         line("baffle.blade_length", p.blade_length) + line("baffle.blade_offset", p.blade_offset) +
         line("baffle.shaft_diameter", p.shaft_diameter) + line("baffle.shaft_length", p.shaft_length) +
         line("baffle.shaft_centre", p.shaft_centre) + line("baffle.shaft_axis", p.shaft_axis) +
         line("baffle.phase_deg", p.phase_deg);
}

std::string canonical_text(const ToteParams& tote, const std::optional<BaffleParams>& baffle) {
  return canonical_text(tote) + (baffle ? canonical_text(*baffle) : std::string("baffle=none\n"));
}

}  // namespace tumble::geometry

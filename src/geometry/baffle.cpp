#include "geometry/baffle.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.hpp"

namespace tumble::geometry {
namespace {

constexpr double pi = 3.14159265358979323846;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

void check_positive(double v, const char* key) {
  if (!(std::isfinite(v) && v > 0.0))
    throw InputError(std::string("geometry: ") + key + " must be a positive length in metres, got " +
                     num(v));
}

Eigen::Vector3d unit_axis(const BaffleParams& p) { return p.shaft_axis.normalized(); }

Eigen::Vector3d blade_centre(const BaffleParams& p, const Eigen::Vector3d& dir) {
  return p.shaft_centre + p.blade_offset * unit_axis(p) + 0.5 * p.blade_width * dir;
}

// The 8 corners of blade plate k, for the fit check and the bounds.
std::vector<Eigen::Vector3d> blade_corners(const BaffleParams& p, const Eigen::Vector3d& dir) {
  const Eigen::Vector3d a = unit_axis(p), side = a.cross(dir);
  const Eigen::Vector3d c = blade_centre(p, dir);
  std::vector<Eigen::Vector3d> out;
  for (int i = -1; i <= 1; i += 2)
    for (int j = -1; j <= 1; j += 2)
      for (int k = -1; k <= 1; k += 2)
        out.push_back(c + i * 0.5 * p.blade_length * a + j * 0.5 * p.blade_width * dir +
                      k * 0.5 * p.blade_thickness * side);
  return out;
}

}  // namespace

BaffleParams default_baffle_for(const ToteParams& tote) {
  validate(tote);
  BaffleParams b;
  b.shaft_centre = Eigen::Vector3d(0.0, 0.0, 0.5 * tote.bin_height);
  b.shaft_length = tote.bin_width;
  return b;
}

void validate(const BaffleParams& p) {
  if (p.n_blades < 1 || p.n_blades > 64)
    throw InputError("geometry: baffle.n_blades must be between 1 and 64, got " +
                     std::to_string(p.n_blades));
  check_positive(p.blade_width, "baffle.blade_width");
  check_positive(p.blade_thickness, "baffle.blade_thickness");
  check_positive(p.blade_length, "baffle.blade_length");
  check_positive(p.shaft_diameter, "baffle.shaft_diameter");
  check_positive(p.shaft_length, "baffle.shaft_length");
  if (!(p.shaft_centre.allFinite() && std::isfinite(p.blade_offset) && std::isfinite(p.phase_deg)))
    throw InputError("geometry: baffle.shaft_centre, blade_offset and phase_deg must be finite");
  const double alen = p.shaft_axis.norm();
  if (!(std::isfinite(alen) && alen > 0.0))
    throw InputError("geometry: baffle.shaft_axis must be a finite non-zero vector");
  if (p.blade_width <= 0.5 * p.shaft_diameter)
    throw InputError("geometry: baffle.blade_width (" + num(p.blade_width) +
                     " m, from the shaft axis) must exceed the shaft radius (" +
                     num(0.5 * p.shaft_diameter) + " m)");
  if (std::abs(p.blade_offset) + 0.5 * p.blade_length > 0.5 * p.shaft_length * (1.0 + 1e-12))
    throw InputError("geometry: baffle blades (blade_length " + num(p.blade_length) +
                     " m, blade_offset " + num(p.blade_offset) +
                     " m) reach past the ends of the shaft (shaft_length " + num(p.shaft_length) +
                     " m)");
}

void validate_fits(const BaffleParams& p, const ToteParams& tote) {
  validate(tote);
  // Along a bin wall the blade length is bounded by the bin width: say so
  // in those words (before the shaft checks), the usual mistake in a
  // blade-length study.
  const double alen = p.shaft_axis.norm();
  if (std::isfinite(alen) && alen > 0.0 && std::isfinite(p.blade_length)) {
    const Eigen::Vector3d a0 = p.shaft_axis / alen;
    if (std::max(std::abs(a0.x()), std::abs(a0.y())) > 1.0 - 1e-12 && p.blade_length > tote.bin_width)
      throw InputError("geometry: baffle.blade_length (" + num(p.blade_length) +
                       " m) is longer than the bin (tote.bin_width " + num(tote.bin_width) + " m)");
  }
  validate(p);
  const Eigen::Vector3d a = unit_axis(p);
  const SolidPtr cavity = make_tote_cavity(tote);
  const double tol = 1e-9 * tote.bin_width;
  const auto dirs = blade_directions(p);
  for (std::size_t k = 0; k < dirs.size(); ++k)
    for (const auto& c : blade_corners(p, dirs[k])) {
      const double d = cavity->distance(c);
      if (d > tol)
        throw InputError("geometry: baffle blade " + std::to_string(k) + " reaches " + num(d) +
                         " m beyond the tote walls at (" + num(c.x()) + ", " + num(c.y()) + ", " +
                         num(c.z()) + ") m; check baffle.blade_length, blade_width, shaft_centre");
    }
  // The shaft: its two end rims, sampled at four points each.
  const Eigen::Vector3d ref = std::abs(a.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d e1 = (ref - ref.dot(a) * a).normalized(), e2 = a.cross(e1);
  const double r = 0.5 * p.shaft_diameter;
  for (int end = -1; end <= 1; end += 2)
    for (const Eigen::Vector3d& e : {Eigen::Vector3d(e1), Eigen::Vector3d(-e1), Eigen::Vector3d(e2), Eigen::Vector3d(-e2)}) {
      const Eigen::Vector3d q = p.shaft_centre + end * 0.5 * p.shaft_length * a + r * e;
      const double d = cavity->distance(q);
      if (d > tol)
        throw InputError("geometry: the baffle shaft reaches " + num(d) +
                         " m beyond the tote walls; check baffle.shaft_length and shaft_centre");
    }
}

std::vector<Eigen::Vector3d> blade_directions(const BaffleParams& p) {
  validate(p);
  const Eigen::Vector3d a = unit_axis(p);
  Eigen::Vector3d ref = Eigen::Vector3d::UnitZ() - a.z() * a;
  if (ref.norm() < 1e-9) ref = Eigen::Vector3d::UnitX() - a.x() * a;
  ref.normalize();
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < p.n_blades; ++k) {
    const double angle = (p.phase_deg + 360.0 * k / p.n_blades) * pi / 180.0;
    out.push_back(Eigen::AngleAxisd(angle, a) * ref);
  }
  return out;
}

SolidPtr make_baffle(const BaffleParams& p) {
  validate(p);
  const Eigen::Vector3d a = unit_axis(p);
  std::vector<SolidPtr> parts{
      make_cylinder(p.shaft_centre, a, 0.5 * p.shaft_diameter, p.shaft_length)};
  for (const auto& dir : blade_directions(p))
    parts.push_back(make_plate(blade_centre(p, dir), a.cross(dir), a, 0.5 * p.blade_length,
                               0.5 * p.blade_width, p.blade_thickness));
  return make_union(std::move(parts));
}

BoundingBox baffle_bounds(const BaffleParams& p) {
  validate(p);
  const Eigen::Vector3d a = unit_axis(p);
  // Cylinder box: +-(L/2 |a_i| + r sqrt(1 - a_i^2)) per axis.
  const double r = 0.5 * p.shaft_diameter;
  Eigen::Vector3d ext;
  for (int i = 0; i < 3; ++i)
    ext[i] = 0.5 * p.shaft_length * std::abs(a[i]) + r * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
  BoundingBox box{p.shaft_centre - ext, p.shaft_centre + ext};
  for (const auto& dir : blade_directions(p))
    for (const auto& c : blade_corners(p, dir)) box = merged(box, {c, c});
  return box;
}

double baffle_volume_closed_form(const BaffleParams& p) {
  validate(p);
  const double r = 0.5 * p.shaft_diameter;
  const double a = std::min(0.5 * p.blade_thickness, r);
  const double buried = a * std::sqrt(std::max(0.0, r * r - a * a)) + r * r * std::asin(a / r);
  const double shaft = pi * r * r * p.shaft_length;
  const double blades = p.n_blades * p.blade_length * (p.blade_width * p.blade_thickness - buried);
  return shaft + blades;
}

}  // namespace tumble::geometry

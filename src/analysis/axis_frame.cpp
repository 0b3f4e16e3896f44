#include "analysis/axis_frame.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tumble::analysis {

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3 normalised(const Vec3& v, const char* what) {
  for (double c : v)
    if (!std::isfinite(c)) throw std::invalid_argument(std::string(what) + " is not finite");
  const double n = std::sqrt(dot(v, v));
  if (!(n > 0.0)) throw std::invalid_argument(std::string(what) + " is the zero vector");
  return {v[0] / n, v[1] / n, v[2] / n};
}

AxisFrame make_axis_frame(const Vec3& axis, const Vec3& centre) {
  for (double c : centre)
    if (!std::isfinite(c)) throw std::invalid_argument("axis centre is not finite");
  AxisFrame f;
  f.axis = normalised(axis, "rotation axis");
  f.centre = centre;
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::fabs(f.axis[i]) < std::fabs(f.axis[k])) k = i;
  Vec3 ek{0.0, 0.0, 0.0};
  ek[k] = 1.0;
  // Gram-Schmidt: |axis[k]| <= 1/sqrt(3), so the remainder has length >= sqrt(2/3).
  const double a = dot(ek, f.axis);
  f.e1 = normalised({ek[0] - a * f.axis[0], ek[1] - a * f.axis[1], ek[2] - a * f.axis[2]}, "e1");
  f.e2 = cross(f.axis, f.e1);
  return f;
}

Vec3 to_axis_frame(const AxisFrame& frame, const Vec3& p) {
  const Vec3 r{p[0] - frame.centre[0], p[1] - frame.centre[1], p[2] - frame.centre[2]};
  return {dot(r, frame.e1), dot(r, frame.e2), dot(r, frame.axis)};
}

}  // namespace tumble::analysis

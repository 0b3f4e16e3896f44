// core/vec3: a plain 3-vector of doubles for device code (Eigen stays on the
// host). POD, so it can live in Kokkos Views and be passed to kernels.
#pragma once
#include <cmath>

#include "core/host_device.hpp"

namespace tumble {

struct Vec3 {
  double x, y, z;
};

TUMBLE_HD Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
TUMBLE_HD Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
TUMBLE_HD Vec3 operator-(Vec3 a) { return {-a.x, -a.y, -a.z}; }
TUMBLE_HD Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
TUMBLE_HD Vec3 operator*(Vec3 a, double s) { return {s * a.x, s * a.y, s * a.z}; }
TUMBLE_HD Vec3& operator+=(Vec3& a, Vec3 b) { a.x += b.x; a.y += b.y; a.z += b.z; return a; }
TUMBLE_HD Vec3& operator-=(Vec3& a, Vec3 b) { a.x -= b.x; a.y -= b.y; a.z -= b.z; return a; }
TUMBLE_HD double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
TUMBLE_HD Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
TUMBLE_HD double norm2(Vec3 a) { return dot(a, a); }
TUMBLE_HD double norm(Vec3 a) { return std::sqrt(dot(a, a)); }

// Row-major 3x3 matrix, used for the body rotation.
struct Mat3 {
  double m[3][3];
};
TUMBLE_HD Vec3 operator*(const Mat3& r, Vec3 a) {
  return {r.m[0][0] * a.x + r.m[0][1] * a.y + r.m[0][2] * a.z,
          r.m[1][0] * a.x + r.m[1][1] * a.y + r.m[1][2] * a.z,
          r.m[2][0] * a.x + r.m[2][1] * a.y + r.m[2][2] * a.z};
}
// Transpose times vector: the inverse of a rotation.
TUMBLE_HD Vec3 transpose_times(const Mat3& r, Vec3 a) {
  return {r.m[0][0] * a.x + r.m[1][0] * a.y + r.m[2][0] * a.z,
          r.m[0][1] * a.x + r.m[1][1] * a.y + r.m[2][1] * a.z,
          r.m[0][2] * a.x + r.m[1][2] * a.y + r.m[2][2] * a.z};
}
// Rotation by angle about the unit axis a (Rodrigues' formula).
inline Mat3 rotation_about(Vec3 a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  Mat3 r{};
  r.m[0][0] = c + a.x * a.x * t;       r.m[0][1] = a.x * a.y * t - a.z * s; r.m[0][2] = a.x * a.z * t + a.y * s;
  r.m[1][0] = a.y * a.x * t + a.z * s; r.m[1][1] = c + a.y * a.y * t;       r.m[1][2] = a.y * a.z * t - a.x * s;
  r.m[2][0] = a.z * a.x * t - a.y * s; r.m[2][1] = a.z * a.y * t + a.x * s; r.m[2][2] = c + a.z * a.z * t;
  return r;
}

}  // namespace tumble

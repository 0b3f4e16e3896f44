// core/vec3: a plain 3-vector (of doubles, or of floats for a contact law
// built in float) for device code (Eigen stays on the host). POD, so it can live in Kokkos Views and be passed to kernels.
#pragma once
#include <cmath>

#include "core/host_device.hpp"

namespace tumble {

// The type T itself, in a context where a template argument is not deduced
// from it (std::type_identity is C++20): `2.0 * v` for a Vec3T<float> v
// takes its scalar type from the vector.
template <class T>
struct same_type {
  using type = T;
};
template <class T>
using scalar_t = typename same_type<T>::type;

// A 3-vector of R. Double is the state's and the host's type (Vec3); a
// mixed build with CUDA (or TUMBLE_LAW_PRECISION=float) runs the contact law on
// Vec3T<float> (core/precision.hpp, LawReal).
template <class R>
struct Vec3T {
  R x, y, z;
};
using Vec3 = Vec3T<double>;

template <class R>
TUMBLE_HD Vec3T<R> operator+(Vec3T<R> a, Vec3T<R> b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class R>
TUMBLE_HD Vec3T<R> operator-(Vec3T<R> a, Vec3T<R> b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class R>
TUMBLE_HD Vec3T<R> operator-(Vec3T<R> a) { return {-a.x, -a.y, -a.z}; }
template <class R>
TUMBLE_HD Vec3T<R> operator*(scalar_t<R> s, Vec3T<R> a) { return {s * a.x, s * a.y, s * a.z}; }
template <class R>
TUMBLE_HD Vec3T<R> operator*(Vec3T<R> a, scalar_t<R> s) { return {s * a.x, s * a.y, s * a.z}; }
template <class R>
TUMBLE_HD Vec3T<R>& operator+=(Vec3T<R>& a, Vec3T<R> b) { a.x += b.x; a.y += b.y; a.z += b.z; return a; }
template <class R>
TUMBLE_HD Vec3T<R>& operator-=(Vec3T<R>& a, Vec3T<R> b) { a.x -= b.x; a.y -= b.y; a.z -= b.z; return a; }
template <class R>
TUMBLE_HD R dot(Vec3T<R> a, Vec3T<R> b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class R>
TUMBLE_HD Vec3T<R> cross(Vec3T<R> a, Vec3T<R> b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class R>
TUMBLE_HD R norm2(Vec3T<R> a) { return dot(a, a); }
template <class R>
TUMBLE_HD R norm(Vec3T<R> a) { return std::sqrt(dot(a, a)); }

// The vector in another precision (each component rounded once when
// narrowing; exact when widening).
template <class To, class From>
TUMBLE_HD Vec3T<To> vec_cast(Vec3T<From> a) {
  return {static_cast<To>(a.x), static_cast<To>(a.y), static_cast<To>(a.z)};
}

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

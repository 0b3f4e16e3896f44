// walls/solid_walls: exact signed distances of the two solids a baffle is
// made of, for walls of kind box (a blade) and cylinder (the shaft), in
// the body frame. Why: the baffle as one signed-distance grid gives one
// contact, with the nearest surface, so a bead in the junction of a blade
// and the shaft, or between two blades, is held by one normal instead of
// two (issue 10, item 5); as one wall per solid, each surface it touches
// is a contact with its own normal and history, as the vessel's face
// planes are.
//
// Distances are exact (Euclidean) outside and inside: phi > 0 in free
// space, phi < 0 inside the solid; the gradient is the unit outward normal
// of the nearest surface point (outside: from that point to x). Plain
// functions of plain data, used by the device kernels and by host tests.
#pragma once
#include <cmath>

#include "core/host_device.hpp"
#include "core/vec3.hpp"

namespace tumble {

// A box: centre c, unit axes u and v (w = u x v), half extents h[3].
// A capped cylinder: centre c, unit axis u, radius h[0], half length h[1].
struct SolidDistance {
  double phi;
  Vec3 gradient;
};

// The 2-D or 3-D rounded-box distance from the per-axis excesses
// a_k = |q_k| - h_k along unit directions e_k (pointing from the centre
// towards x on each axis): outside, the length of the positive excesses;
// inside, the largest (negative) excess, with that axis's direction.
template <int N>
TUMBLE_HD SolidDistance excess_distance(const double (&a)[N], const Vec3 (&e)[N]) {
  double outside2 = 0.0;
  Vec3 towards{0.0, 0.0, 0.0};
  int largest = 0;
  for (int k = 0; k < N; ++k) {
    if (a[k] > 0.0) {
      outside2 += a[k] * a[k];
      towards += a[k] * e[k];
    }
    if (a[k] > a[largest]) largest = k;
  }
  if (outside2 > 0.0) {
    const double d = std::sqrt(outside2);
    return {d, (1.0 / d) * towards};
  }
  return {a[largest], e[largest]};
}

TUMBLE_HD double sign_of(double s) { return s < 0.0 ? -1.0 : 1.0; }

TUMBLE_HD SolidDistance box_distance(Vec3 x, Vec3 c, Vec3 u, Vec3 v, const double (&h)[3]) {
  const Vec3 w = cross(u, v);
  const Vec3 d = x - c;
  const double q[3] = {dot(d, u), dot(d, v), dot(d, w)};
  const Vec3 axes[3] = {u, v, w};
  double a[3];
  Vec3 e[3];
  for (int k = 0; k < 3; ++k) {
    a[k] = std::fabs(q[k]) - h[k];
    e[k] = sign_of(q[k]) * axes[k];
  }
  return excess_distance<3>(a, e);
}

// `side` is any unit vector perpendicular to u, the radial direction used on
// the axis itself (where every direction is as near).
TUMBLE_HD SolidDistance cylinder_distance(Vec3 x, Vec3 c, Vec3 u, Vec3 side, double radius,
                                                       double half_length) {
  const Vec3 d = x - c;
  const double s = dot(d, u);
  const Vec3 radial = d - s * u;
  const double rho = norm(radial);
  const double a[2] = {rho - radius, std::fabs(s) - half_length};
  const Vec3 e[2] = {rho > 0.0 ? (1.0 / rho) * radial : side, sign_of(s) * u};
  return excess_distance<2>(a, e);
}

}  // namespace tumble

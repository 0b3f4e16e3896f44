// laws/rolling_torque: constant directional rolling resistance (SPEC.md
// section 1):  T_r = -mu_r R |F_n| w_hat.
// w_hat is the unit vector of the particle's own angular velocity (the
// choice SPEC.md allows; documented in docs/physics.md). The contact kernels
// only sum the magnitudes mu_r R |F_n|; the integrator applies them, limited
// so that within one step they at most stop the spin (apply_rolling_resistance).
#pragma once
#include <cmath>

#include "core/host_device.hpp"
#include "core/vec3.hpp"

namespace tumble::laws {

template <class R>
TUMBLE_HD R rolling_resistance(scalar_t<R> mu_r, scalar_t<R> radius, R f_n_total) {
  return mu_r * radius * f_n_total;
}

// Reduces |w| by at most dt * torque / I along w_hat, never past zero: the
// resistance can stop the rotation but not reverse it.
TUMBLE_HD Vec3 apply_rolling_resistance(Vec3 w, double torque, double inv_inertia, double dt) {
  const double speed = norm(w);
  const double reduction = dt * torque * inv_inertia;
  if (speed <= reduction) return Vec3{0.0, 0.0, 0.0};
  return ((speed - reduction) / speed) * w;
}

}  // namespace tumble::laws

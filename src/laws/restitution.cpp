#include "laws/restitution.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tumble::laws {
namespace {

struct State {
  double s, u;  // overlap and its rate, dimensionless
};

// The dimensionless normal force (clipped), k the damping term's factor:
// sqrt(4.5) c_n (Hertz) or 2 zeta (linear).
// At s = 0 the bodies touch: the linear dashpot pushes at once (k u at the
// first touch, the force's jump), the Hertz one does not (s^0.25 = 0).
double dimensionless_force(double s, double u, double k, NormalLaw law) {
  if (!(s >= 0.0)) return 0.0;
  const double force = law == NormalLaw::linear ? s + k * u : s * std::sqrt(s) + k * std::sqrt(std::sqrt(s)) * u;
  return force > 0.0 ? force : 0.0;
}

double damping_factor(double c_n, NormalLaw law) { return law == NormalLaw::linear ? 2.0 * c_n : std::sqrt(4.5) * c_n; }

State rate(State y, double k, NormalLaw law) { return {y.u, -dimensionless_force(y.s, y.u, k, law)}; }

// One classical RK4 step of length h.
State rk4(State y, double h, double k, NormalLaw law) {
  const State k1 = rate(y, k, law);
  const State k2 = rate({y.s + 0.5 * h * k1.s, y.u + 0.5 * h * k1.u}, k, law);
  const State k3 = rate({y.s + 0.5 * h * k2.s, y.u + 0.5 * h * k2.u}, k, law);
  const State k4 = rate({y.s + h * k3.s, y.u + h * k3.u}, k, law);
  return {y.s + h / 6.0 * (k1.s + 2 * k2.s + 2 * k3.s + k4.s), y.u + h / 6.0 * (k1.u + 2 * k2.u + 2 * k3.u + k4.u)};
}

}  // namespace

ImpactSolution dimensionless_impact(double c_n, NormalLaw law) {
  if (!(c_n >= 0.0)) throw std::invalid_argument("damping coefficient c_n must be >= 0");
  const double k = damping_factor(c_n, law);
  // Classical RK4; the s^0.25 term is not smooth at s = 0, so the step is
  // small (the undamped contact lasts about 3.2 time units, the linear one
  // pi). The step across the clip (the force's kink where a damped contact
  // stops pushing) costs less than 1e-10 of e: measured against the linear
  // law's closed form (tests/unit/law_choice_test.cpp).
  const double h = 2.0e-5;
  State y{0.0, 1.0};
  double tau = 0.0, smax = 0.0;
  for (long step = 0; step < 20000000; ++step) {
    const State next = rk4(y, h, k, law);
    if (next.s <= 0.0 && step > 0) {
      // Separation inside this step: interpolate the crossing linearly.
      const double frac = y.s / (y.s - next.s);
      return {-(y.u + frac * (next.u - y.u)), tau + frac * h, smax};
    }
    y = next;
    tau += h;
    if (y.s > smax) smax = y.s;
  }
  return {0.0, tau, smax};
}

double restitution_from_damping(double c_n, NormalLaw law) { return dimensionless_impact(c_n, law).restitution; }

double damping_from_restitution(double e, NormalLaw law) {
  if (!(e >= 0.01 && e <= 1.0))
    throw std::invalid_argument("restitution must be in [0.01, 1], got " + std::to_string(e));
  if (e == 1.0) return 0.0;
  double lo = 0.0, hi = 0.1;
  while (restitution_from_damping(hi, law) > e) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e3) throw std::runtime_error("restitution calibration did not bracket e = " + std::to_string(e));
  }
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (restitution_from_damping(mid, law) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

namespace {

double undamped_duration(NormalLaw law) {
  static const double hertz = dimensionless_impact(0.0, NormalLaw::hertz).duration;
  return law == NormalLaw::linear ? M_PI : hertz;
}

// restitution_step_error with the exact e already known.
double step_error(double c_n, double exact, double steps, NormalLaw law) {
  const double h = undamped_duration(law) / steps;
  const double k = damping_factor(c_n, law);
  double worst = 0.0;
  for (int phase = 0; phase < 8; ++phase) {
    // Approach from a gap of phase/8 of a step: the first touch falls at
    // different points within a step.
    double s = -h * phase / 8.0, u = 1.0, a = 0.0;
    bool touched = false;
    for (long step = 0; step < 100 * static_cast<long>(steps) + 100; ++step) {
      u += 0.5 * h * a;  // opening half kick
      s += h * u;        // drift
      if (s > 0.0) touched = true;
      a = -dimensionless_force(s, u, k, law);  // at the half-step velocity
      u += 0.5 * h * a;  // closing half kick
      if (touched && s <= 0.0) break;
    }
    worst = std::max(worst, std::fabs(-u - exact) / exact);
  }
  return worst;
}

}  // namespace

double restitution_step_error(double c_n, double steps, NormalLaw law) {
  return step_error(c_n, restitution_from_damping(c_n, law), steps, law);
}

double steps_for_restitution(double c_n, double tolerance, double at_least, NormalLaw law) {
  const double exact = restitution_from_damping(c_n, law);
  double lo = at_least;
  if (step_error(c_n, exact, lo, law) <= tolerance) return lo;
  double hi = 2.0 * lo;
  while (step_error(c_n, exact, hi, law) > tolerance) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e5) return hi;  // e far below what any case uses
  }
  for (int it = 0; it < 12; ++it) {
    const double mid = 0.5 * (lo + hi);
    (step_error(c_n, exact, mid, law) > tolerance ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace tumble::laws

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

State rate(State y, double k) {
  const double s = y.s > 0.0 ? y.s : 0.0;
  double force = s * std::sqrt(s) + k * std::sqrt(std::sqrt(s)) * y.u;
  if (force < 0.0) force = 0.0;
  return {y.u, -force};
}

}  // namespace

ImpactSolution dimensionless_impact(double c_n) {
  if (!(c_n >= 0.0)) throw std::invalid_argument("damping coefficient c_n must be >= 0");
  const double k = std::sqrt(4.5) * c_n;
  // Classical RK4; the s^0.25 term is not smooth at s = 0, so the step is
  // small (the undamped contact lasts about 3.2 time units).
  const double h = 2.0e-5;
  State y{0.0, 1.0};
  double tau = 0.0, smax = 0.0;
  for (long step = 0; step < 20000000; ++step) {
    const State k1 = rate(y, k);
    const State k2 = rate({y.s + 0.5 * h * k1.s, y.u + 0.5 * h * k1.u}, k);
    const State k3 = rate({y.s + 0.5 * h * k2.s, y.u + 0.5 * h * k2.u}, k);
    const State k4 = rate({y.s + h * k3.s, y.u + h * k3.u}, k);
    const State next{y.s + h / 6.0 * (k1.s + 2 * k2.s + 2 * k3.s + k4.s),
                     y.u + h / 6.0 * (k1.u + 2 * k2.u + 2 * k3.u + k4.u)};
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

double restitution_from_damping(double c_n) { return dimensionless_impact(c_n).restitution; }

double damping_from_restitution(double e) {
  if (!(e >= 0.01 && e <= 1.0))
    throw std::invalid_argument("restitution must be in [0.01, 1], got " + std::to_string(e));
  if (e == 1.0) return 0.0;
  double lo = 0.0, hi = 0.1;
  while (restitution_from_damping(hi) > e) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e3) throw std::runtime_error("restitution calibration did not bracket e = " + std::to_string(e));
  }
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (restitution_from_damping(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

namespace {

double undamped_duration() {
  static const double duration = dimensionless_impact(0.0).duration;
  return duration;
}

// restitution_step_error with the exact e already known.
double step_error(double c_n, double exact, double steps) {
  const double h = undamped_duration() / steps;
  const double k = std::sqrt(4.5) * c_n;
  double worst = 0.0;
  for (int phase = 0; phase < 8; ++phase) {
    // Approach from a gap of phase/8 of a step: the first touch falls at
    // different points within a step.
    double s = -h * phase / 8.0, u = 1.0, a = 0.0;
    bool touched = false;
    for (long step = 0; step < 100 * static_cast<long>(steps) + 100; ++step) {
      u += 0.5 * h * a;  // opening half kick
      s += h * u;        // drift
      a = 0.0;
      if (s > 0.0) {
        touched = true;
        const double force = s * std::sqrt(s) + k * std::sqrt(std::sqrt(s)) * u;  // at the half-step velocity
        a = force > 0.0 ? -force : 0.0;
      }
      u += 0.5 * h * a;  // closing half kick
      if (touched && s <= 0.0) break;
    }
    worst = std::max(worst, std::fabs(-u - exact) / exact);
  }
  return worst;
}

}  // namespace

double restitution_step_error(double c_n, double steps) {
  return step_error(c_n, restitution_from_damping(c_n), steps);
}

double steps_for_restitution(double c_n, double tolerance, double at_least) {
  const double exact = restitution_from_damping(c_n);
  double lo = at_least;
  if (step_error(c_n, exact, lo) <= tolerance) return lo;
  double hi = 2.0 * lo;
  while (step_error(c_n, exact, hi) > tolerance) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e5) return hi;  // e far below what any case uses
  }
  for (int it = 0; it < 12; ++it) {
    const double mid = 0.5 * (lo + hi);
    (step_error(c_n, exact, mid) > tolerance ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace tumble::laws

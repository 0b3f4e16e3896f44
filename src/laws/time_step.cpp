#include "laws/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "laws/restitution.hpp"

namespace tumble::laws {

double rayleigh_time(double radius, double density, double youngs, double poisson) {
  const double shear = youngs / (2.0 * (1.0 + poisson));
  return M_PI * radius * std::sqrt(density / shear) / (0.1631 * poisson + 0.8766);
}

double hertz_contact_time(double r_eff, double m_eff, double y_star, double speed) {
  return 2.868 * std::pow(m_eff * m_eff / (r_eff * y_star * y_star * speed), 0.2);
}

double linear_contact_time(double m_eff, double k_n) { return M_PI * std::sqrt(m_eff / k_n); }

TimeStepLimits limits_from_times(double rayleigh, double hertz, const std::vector<double>& damping, NormalLaw law) {
  TimeStepLimits l{};
  l.law = law;
  l.rayleigh = rayleigh;
  l.hertz = hertz;
  l.restitution = std::numeric_limits<double>::infinity();
  // Contact classes and pairs often share a damping: each value is searched once.
  std::vector<double> values(damping);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  for (double c_n : values)
    if (c_n > 0.0)
      l.restitution = std::min(l.restitution, hertz / steps_for_restitution(c_n, restitution_tolerance, 30.0, law));
  l.recommended = std::min({0.1 * rayleigh, hertz / 30.0, l.restitution});
  l.unsafe = std::min(0.3 * rayleigh, hertz / 8.0);
  return l;
}

TimeStepLimits time_step_limits(double min_radius, double density, double youngs, double poisson,
                                double characteristic_speed) {
  const double mass = density * 4.0 / 3.0 * M_PI * min_radius * min_radius * min_radius;
  const double y_star = 0.5 * youngs / (1.0 - poisson * poisson);
  return limits_from_times(rayleigh_time(min_radius, density, youngs, poisson),
                           hertz_contact_time(0.5 * min_radius, 0.5 * mass, y_star, characteristic_speed));
}

std::string check_time_step(double dt, const TimeStepLimits& l) {
  if (dt > 0.0 && dt <= l.unsafe) return {};
  char text[400];
  std::snprintf(text, sizeof text,
                "time step %.4g s is unsafe: it must be > 0 and <= %.4g s (0.3 x Rayleigh time %.4g s, "
                "1/8 of the %s contact time %.4g s); recommended %.4g s",
                dt, l.unsafe, l.rayleigh, l.law == NormalLaw::linear ? "linear" : "Hertz", l.hertz, l.recommended);
  return text;
}

std::string restitution_warning(double dt, const TimeStepLimits& l, const std::vector<double>& damping) {
  const NormalLaw law = l.law;
  if (!(dt > l.restitution)) return {};
  double worst = 0.0, e_worst = 1.0;
  for (double c_n : damping) {
    if (!(c_n > 0.0)) continue;
    const double error = restitution_step_error(c_n, l.hertz / dt, law);
    if (error > worst) {
      worst = error;
      e_worst = restitution_from_damping(c_n, law);
    }
  }
  char text[400];
  std::snprintf(text, sizeof text,
                "time step %.4g s resolves the contact of restitution %.3g with %.3g steps per %s contact "
                "time: the restitution may come out up to %.2g %% off; %.4g s or less keeps it within %.2g %%",
                dt, e_worst, l.hertz / dt, law == NormalLaw::linear ? "linear" : "Hertz", 100.0 * worst, l.restitution, 100.0 * restitution_tolerance);
  return text;
}

}  // namespace tumble::laws

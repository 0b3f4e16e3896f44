// laws/time_step: the critical times that bound a stable, accurate DEM step.
//  Rayleigh time (shear wave crossing a particle; Li, Xu & Thornton 2005):
//    t_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766),  G = Y / (2 (1 + nu))
//  Hertz contact duration at impact speed v (Johnson 1985, eq. 11.24):
//    t_H = 2.868 (m*^2 / (R* Y*^2 v))^(1/5)
//  Linear spring-dashpot: the undamped contact lasts t_L = pi sqrt(m* / k_n)
//  at any speed, and takes the Hertz time's place below.
//  Restitution: at low e the dashpot acts within a few steps of the first
//  touch and the integrator misses e (first order in dt): the step must
//  resolve it too (restitution_step_error).
#pragma once
#include <string>
#include <vector>

#include "laws/restitution.hpp"

namespace tumble::laws {

double rayleigh_time(double radius, double density, double youngs, double poisson);
double hertz_contact_time(double r_eff, double m_eff, double y_star, double speed);
double linear_contact_time(double m_eff, double k_n);

struct TimeStepLimits {
  double rayleigh;     // t_R of the smallest particle
  double hertz;        // t_H of two smallest particles at the characteristic speed (t_L for the linear law)
  double restitution;  // the largest step that keeps every contact class's e within 0.5 % (infinite if none limits)
  double recommended;  // min(0.1 t_R, t_H / 30, restitution)
  double unsafe;       // a step above min(0.3 t_R, t_H / 8) is refused
  NormalLaw law = NormalLaw::hertz;  // which contact time `hertz` is, for messages
};

// The relative restitution error a step may cause (laws/restitution.hpp,
// restitution_step_error), for "auto" and for the warning on a given step.
constexpr double restitution_tolerance = 0.005;

// The rule applied to given critical times (the tightest over a case's
// materials and contacts), and the normal damping coefficients of its
// contact classes.
TimeStepLimits limits_from_times(double rayleigh, double hertz, const std::vector<double>& damping = {},
                                 NormalLaw law = NormalLaw::hertz);

TimeStepLimits time_step_limits(double min_radius, double density, double youngs, double poisson,
                                double characteristic_speed);

// Empty when dt is acceptable, else a message giving the limits.
std::string check_time_step(double dt, const TimeStepLimits& limits);


// Empty when dt keeps the restitution within restitution_tolerance, else a
// warning that says by how much it may miss and which step would not.
// The normal law is the limits' own (TimeStepLimits::law).
std::string restitution_warning(double dt, const TimeStepLimits& limits, const std::vector<double>& damping);

}  // namespace tumble::laws

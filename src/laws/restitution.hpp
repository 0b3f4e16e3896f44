// laws/restitution: the calibration between the normal damping coefficient
// c_n and the coefficient of restitution e, by integrating the 1-D contact
// ODE with exactly the force law of normal_force.hpp (clipping included).
//
// With overlap x = X s, time t = T tau, X = (m* v0^2 / K)^(2/5), T = X / v0,
// K = (4/3) Y* sqrt(R*), the law m* x'' = -max(K x^1.5 + C x^0.25 x', 0),
// C = c_n sqrt(6 m* Y*) R*^(1/4), becomes
//     s'' = -max(s^1.5 + sqrt(4.5) c_n s^0.25 s', 0),  s(0) = 0, s'(0) = 1,
// free of m*, R*, Y* and v0: e depends on c_n alone (SPEC.md section 1).
//
// The linear spring-dashpot (laws/linear_spring_dashpot.hpp) with damping
// ratio zeta: x = X s, t = T tau, T = sqrt(m* / k_n), X = v0 T give
//     s'' = -max(s + 2 zeta s', 0),
// e depends on zeta alone; the undamped contact lasts pi. Each function
// takes the normal law; "c_n" is then zeta.
#pragma once

namespace tumble::laws {

enum class NormalLaw { hertz, linear };

struct ImpactSolution {
  double restitution;    // e = -s'(end)
  double duration;       // contact time in units of T
  double max_overlap;    // in units of X
};

// Solves the dimensionless impact for damping coefficient c_n >= 0.
ImpactSolution dimensionless_impact(double c_n, NormalLaw law = NormalLaw::hertz);

double restitution_from_damping(double c_n, NormalLaw law = NormalLaw::hertz);

// Inverse by bisection; e must lie in [0.01, 1]. Accurate to ~1e-10 in e
// (the linear law against its closed form, tests/unit/law_choice_test.cpp).
double damping_from_restitution(double e, NormalLaw law = NormalLaw::hertz);

// The restitution the engine's integrator (integration/velocity_verlet:
// kick, drift, force at the half-step velocity, kick) gives with `steps`
// time steps per undamped contact duration, as the worst relative error
// against the exact e over 8 phases of the first touch within a step.
// Why: the dashpot is evaluated with half-step velocities, and at low e it
// acts over a few steps only, so a step fine enough for the spring can
// still miss e (e = 0.2 came out 1.4 % low at 44 steps per contact).
double restitution_step_error(double c_n, double steps, NormalLaw law = NormalLaw::hertz);

// The fewest steps per undamped contact duration (>= `at_least`) that keep
// restitution_step_error(c_n, steps) <= tolerance; found by doubling and
// bisection, the error falling with the step.
double steps_for_restitution(double c_n, double tolerance, double at_least, NormalLaw law = NormalLaw::hertz);

}  // namespace tumble::laws

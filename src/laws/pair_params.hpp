// laws/pair_params: the material constants one contact needs, already mixed
// for the pair (SPEC.md section 1). Built on the host from the case's
// materials and interaction table; read by the contact kernels.
#pragma once

namespace tumble::laws {

struct Material {
  double density;        // kg/m3
  double youngs_modulus; // Pa
  double poisson_ratio;  // -
};

// Constants of the contact between two materials.
struct PairParams {
  double y_star;       // effective Young's modulus Y*, 1/Y* = (1-nu_i^2)/Y_i + (1-nu_j^2)/Y_j
  double slip_factor;  // (2 - nu) / (2 (1 - nu)), Mindlin's ratio of normal to tangential stiffness
  double mu_s;         // sliding friction coefficient
  double mu_r;         // rolling friction coefficient (dimensionless, multiplies R)
  double c_n;          // normal damping coefficient of the non-linear dashpot
  double c_t;          // tangential damping coefficient
};

// Interaction constants a case gives for a class of contacts (particle-particle
// or particle-wall); the damping is already converted from restitution.
struct Interaction {
  double mu_s;
  double mu_r;
  double c_n;
  double c_t;
};

inline PairParams mix(const Material& a, const Material& b, const Interaction& in) {
  PairParams p{};
  p.y_star = 1.0 / ((1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus +
                    (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus);
  // For unequal materials nu is averaged; for equal ones this is exact.
  const double nu = 0.5 * (a.poisson_ratio + b.poisson_ratio);
  p.slip_factor = (2.0 - nu) / (2.0 * (1.0 - nu));
  p.mu_s = in.mu_s;
  p.mu_r = in.mu_r;
  p.c_n = in.c_n;
  p.c_t = in.c_t;
  return p;
}

}  // namespace tumble::laws

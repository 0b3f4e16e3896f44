// laws/pair_params: the material constants one contact needs, already mixed
// for the pair (SPEC.md section 1). Built on the host from the case's
// materials and interaction table; read by the contact kernels.
#pragma once

namespace tumble::laws {

// Which law a case's contacts follow ([contact] law, the same for every
// pair; docs/physics.md sections 3 and 4 say which published model each is).
// The two Hertz laws share the normal force and its restitution
// calibration and differ in the tangential part; the linear law replaces
// both parts.
enum class ContactLaw : int {
  // The study's law (SPEC.md section 1; Zhou, Xu, Yu & Zulli 2002): the
  // simplified Mindlin-Deresiewicz spring whose stiffness falls with slip.
  zhou2002 = 0,
  // Hertz-Mindlin "no slip": a linear tangential spring k_t = 8 G* a at
  // every slip, capped by Coulomb on the total normal force.
  hertz_mindlin_no_slip = 1,
  // Linear spring-dashpot (Cundall & Strack 1979): constant normal and
  // tangential stiffnesses k_n, k_t given by the case, linear dashpots,
  // Coulomb on the total normal force. For comparison runs.
  linear_spring_dashpot = 2,
};

struct Material {
  double density;        // kg/m3 (unused for a rigid wall)
  double youngs_modulus; // Pa (unused when rigid)
  double poisson_ratio;  // - (unused when rigid)
  bool rigid = false;    // a wall that does not deform: the pair's compliance is the other body's alone
};

// Constants of the contact between two materials.
struct PairParams {
  double y_star;       // effective Young's modulus Y*, 1/Y* = (1-nu_i^2)/Y_i + (1-nu_j^2)/Y_j
  double slip_factor;  // Y* / (4 G*): delta_t,max = mu_s delta_n slip_factor (Mindlin; see mix)
  double mu_s;         // sliding friction coefficient
  double mu_r;         // rolling friction coefficient (dimensionless, multiplies R)
  double c_n;          // normal damping coefficient of the non-linear dashpot (the linear law: damping ratio)
  double c_t;          // tangential damping coefficient (the linear law: tangential damping ratio)
  ContactLaw law = ContactLaw::zhou2002;
  double k_n = 0.0;    // N/m, the linear law's normal stiffness (unused by the Hertz laws)
  double k_t = 0.0;    // N/m, the linear law's tangential stiffness
};

// Interaction constants a case gives for a class of contacts (particle-particle
// or particle-wall); the damping is already converted from restitution.
struct Interaction {
  double mu_s;
  double mu_r;
  double c_n;
  double c_t;
  ContactLaw law = ContactLaw::zhou2002;
  double k_n = 0.0;  // the linear law's stiffnesses, N/m
  double k_t = 0.0;
};

// Compliances of one body: (1 - nu^2) / Y for the normal, (2 - nu) / G for
// the tangential direction (Johnson 1985, Contact Mechanics, eqs. 4.22 and
// 7.31: 1/Y* and 1/G* are the sums over the two bodies). A rigid body adds
// nothing.
inline double normal_compliance(const Material& m) {
  return m.rigid ? 0.0 : (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus;
}
inline double tangential_compliance(const Material& m) {
  const double shear_modulus = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
  return m.rigid ? 0.0 : (2.0 - m.poisson_ratio) / shear_modulus;
}

// The slip factor follows from the two stiffnesses. Mindlin's tangential
// spring starts at k_t = 8 G* a and the law's initial slope is
// (3/2) mu_s F_cn / delta_t,max; with F_cn = (4/3) Y* a delta_n this gives
// delta_t,max = mu_s delta_n Y* / (4 G*). For two bodies of one material
// Y*/(4 G*) = (2 - nu) / (2 (1 - nu)), SPEC.md section 1; for unequal
// materials and rigid walls this is the exact mixed form (the mean of the
// two Poisson ratios, used before 2026-12-15, made an aluminium sphere's
// spring on a nu = 0 wall 13 % too stiff).
inline PairParams mix(const Material& a, const Material& b, const Interaction& in) {
  PairParams p{};
  p.mu_s = in.mu_s;
  p.mu_r = in.mu_r;
  p.c_n = in.c_n;
  p.c_t = in.c_t;
  p.law = in.law;
  p.k_n = in.k_n;
  p.k_t = in.k_t;
  const double normal = normal_compliance(a) + normal_compliance(b);
  if (!(normal > 0.0)) return p;  // two rigid bodies: never in contact (particles are never rigid)
  p.y_star = 1.0 / normal;
  p.slip_factor = (tangential_compliance(a) + tangential_compliance(b)) / (4.0 * normal);  // Y* / (4 G*)
  return p;
}

}  // namespace tumble::laws

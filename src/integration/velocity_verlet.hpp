// integration/velocity_verlet: second-order kick-drift-kick integration of
// translation and rotation (spheres: the inertia tensor is isotropic, so w
// needs no body-frame treatment). Contact forces are evaluated with the
// half-step velocities, as is usual in DEM codes with velocity-dependent
// damping. The rolling resistance is applied here, limited so that it stops
// but never reverses the spin within a half step.
//
// Why `advance` fuses kicks and the drift: on a GPU each kernel launch and
// each pass over the particle arrays costs about as much as the arithmetic.
// The closing half kick of one step and the opening half kick of the next
// use the same forces, so they run in one kernel with the drift and the
// neighbour-list displacement test. The two half kicks are still applied one
// after the other, exactly as two separate kernels would, so the result is
// bitwise the same as kick; kick; drift.
#pragma once
#include <Kokkos_Core.hpp>

#include "laws/rolling_torque.hpp"
#include "particles/particle_state.hpp"

namespace tumble {

// One half kick of particle i with its current force and torque.
template <class Space>
KOKKOS_INLINE_FUNCTION void half_kick(const ParticleState<Space>& p, int i, double half_dt) {
  const double im = p.vel(i, 3), ii = p.inv_inertia(i);
  const Vec3 v = load3(p.vel, i) + (half_dt * im) * load3(p.load, i);
  store3(p.vel, i, v);
  const Vec3 w = load3(p.spin, i) + (half_dt * ii) * load3(p.torque, i);
  store3(p.spin, i, laws::apply_rolling_resistance(w, p.load(i, 3), ii, half_dt));
}

template <class Space>
void kick(const ParticleState<Space>& p, double half_dt) {
  Kokkos::parallel_for(
      "tumble::Integration::kick", Kokkos::RangePolicy<Space>(0, p.n),
      KOKKOS_LAMBDA(int i) { half_kick(p, i, half_dt); });
}

// The displacement test of the neighbour list. The steps of a run are
// launched in batches without waiting for the device in between
// (integration/simulation_impl.hpp, run_steps); `stale` holds 0 while the
// list is valid and otherwise the batch position (1, 2, ...) of the step
// whose drift took a particle more than half the skin from where it was at
// the build. Every later kernel of the batch sees it and does nothing, so
// the host can rebuild the list and go on from exactly that step.
template <class Space>
struct DisplacementCheck {
  Kokkos::View<double* [3], Kokkos::LayoutRight, Space> x_at_build;
  Kokkos::View<int, Space> stale;
  double skin2;  // skin^2 (m^2); stale when 4 |x - x_at_build|^2 > skin^2
};

// Step `position` of a batch (1-based): `half_kicks` (1 or 2) half kicks,
// then the drift x += dt v, then the displacement test. Skipped when an
// earlier step of the batch found the list stale; threads of this same step
// that see their peers' mark still finish the step.
template <class Space>
void advance(const ParticleState<Space>& p, int half_kicks, double half_dt, double dt, const DisplacementCheck<Space>& check,
             int position) {
  const auto x0 = check.x_at_build;
  const auto stale = check.stale;
  const double skin2 = check.skin2;
  Kokkos::parallel_for(
      "tumble::Integration::advance", Kokkos::RangePolicy<Space>(0, p.n), KOKKOS_LAMBDA(int i) {
        const int mark = stale();
        if (mark != 0 && mark != position) return;
        for (int k = 0; k < half_kicks; ++k) half_kick(p, i, half_dt);
        const double x = p.pos(i, 0) + dt * p.vel(i, 0);
        const double y = p.pos(i, 1) + dt * p.vel(i, 1);
        const double z = p.pos(i, 2) + dt * p.vel(i, 2);
        p.pos(i, 0) = x;
        p.pos(i, 1) = y;
        p.pos(i, 2) = z;
        const double dx = x - x0(i, 0), dy = y - x0(i, 1), dz = z - x0(i, 2);
        // The test 4 max|d|^2 > skin^2, made particle by particle.
        if (4.0 * (dx * dx + dy * dy + dz * dz) > skin2) stale() = position;  // every writer writes the same value
      });
}

}  // namespace tumble

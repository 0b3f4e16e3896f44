// integration/velocity_verlet: second-order kick-drift-kick integration of
// translation and rotation (spheres: the inertia tensor is isotropic, so w
// needs no body-frame treatment). Contact forces are evaluated with the
// half-step velocities, as is usual in DEM codes with velocity-dependent
// damping. The rolling resistance is applied here, limited so that it stops
// but never reverses the spin within a half step.
#pragma once
#include <Kokkos_Core.hpp>

#include "laws/rolling_torque.hpp"
#include "particles/particle_state.hpp"

namespace tumble {

template <class Space>
void kick(const ParticleState<Space>& p, double half_dt) {
  Kokkos::parallel_for(
      "tumble::Integration::kick", Kokkos::RangePolicy<Space>(0, p.n), KOKKOS_LAMBDA(int i) {
        const double im = p.inv_mass(i), ii = p.inv_inertia(i);
        store3(p.v, i, load3(p.v, i) + (half_dt * im) * load3(p.force, i));
        const Vec3 w = load3(p.w, i) + (half_dt * ii) * load3(p.torque, i);
        store3(p.w, i, laws::apply_rolling_resistance(w, p.rolling(i), ii, half_dt));
      });
}

template <class Space>
void drift(const ParticleState<Space>& p, double dt) {
  Kokkos::parallel_for(
      "tumble::Integration::drift", Kokkos::RangePolicy<Space>(0, p.n),
      KOKKOS_LAMBDA(int i) { store3(p.x, i, load3(p.x, i) + dt * load3(p.v, i)); });
}

}  // namespace tumble

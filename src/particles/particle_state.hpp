// particles/particle_state: the particle arrays (structure of arrays) in the
// memory space of one Kokkos execution space. Owned by the Simulation; the
// contact and integration kernels read and write them. Nothing here knows
// about contacts or walls.
#pragma once
#include <Kokkos_Core.hpp>
#include <cstdint>
#include <string>

#include "core/vec3.hpp"
#include "particles/particle_spec.hpp"

namespace tumble {

template <class Space>
struct ParticleState {
  using Vectors = Kokkos::View<double* [3], Space>;
  using Scalars = Kokkos::View<double*, Space>;
  using Ints = Kokkos::View<int*, Space>;
  using Ids = Kokkos::View<std::int64_t*, Space>;

  Vectors x, v, w;       // position (lab frame), velocity, angular velocity
  Vectors force, torque; // from contacts (+ gravity in force); torque excludes rolling
  Scalars rolling;       // summed rolling-resistance magnitude, applied by the integrator
  Scalars radius, inv_mass, inv_inertia;
  Ints material, species;
  Ids id;                // stable global id 0..n-1, survives re-ordering
  int n = 0;

  ParticleState() = default;
  explicit ParticleState(int count) { allocate(count); }

  void allocate(int count) {
    n = count;
    x = Vectors("tumble::particles::x", n);
    v = Vectors("tumble::particles::v", n);
    w = Vectors("tumble::particles::w", n);
    force = Vectors("tumble::particles::force", n);
    torque = Vectors("tumble::particles::torque", n);
    rolling = Scalars("tumble::particles::rolling", n);
    radius = Scalars("tumble::particles::radius", n);
    inv_mass = Scalars("tumble::particles::inv_mass", n);
    inv_inertia = Scalars("tumble::particles::inv_inertia", n);
    material = Ints("tumble::particles::material", n);
    species = Ints("tumble::particles::species", n);
    id = Ids("tumble::particles::id", n);
  }

  std::size_t bytes() const {
    return static_cast<std::size_t>(n) * (19 * sizeof(double) + 2 * sizeof(int) +
                                          sizeof(std::int64_t));
  }
};

template <class View>
KOKKOS_INLINE_FUNCTION Vec3 load3(const View& a, int i) {
  return Vec3{a(i, 0), a(i, 1), a(i, 2)};
}
template <class View>
KOKKOS_INLINE_FUNCTION void store3(const View& a, int i, Vec3 value) {
  a(i, 0) = value.x;
  a(i, 1) = value.y;
  a(i, 2) = value.z;
}

}  // namespace tumble

// particles/particle_spec: one particle as the host describes it (case file,
// filling, checkpoint). Plain data, no Kokkos.
#pragma once
#include "core/vec3.hpp"

namespace tumble {

// Host-side description of one particle, as read from a case or a checkpoint.
struct ParticleSpec {
  Vec3 x{0, 0, 0}, v{0, 0, 0}, w{0, 0, 0};
  double radius = 0;
  int material = 0;
  int species = 0;
};

}  // namespace tumble

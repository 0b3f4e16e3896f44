// walls/walls: the solid boundaries particles touch: infinite planes and
// signed-distance grids (the blender vessel and baffle, built by geometry/).
// Walls marked `rotating` turn rigidly with the blender body: particles are
// taken into the body frame to query them, normals and forces come back to
// the lab frame, and the wall velocity at the contact is omega a x (x - c).
#pragma once
#include <Kokkos_Core.hpp>

#include "walls/wall_spec.hpp"

namespace tumble {

template <class Space>
struct WallSet {
  Kokkos::View<WallSpec*, Space> specs;
  Kokkos::View<double*, Space> phi;   // all grids' node values, concatenated
  Kokkos::View<double*, Space> grad;  // all grids' node gradients
  int count = 0;
};

}  // namespace tumble

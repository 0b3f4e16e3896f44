// walls/walls: the solid boundaries particles touch: infinite planes and
// signed-distance grids (the blender vessel and baffle, built by geometry/,
// stored on the device as narrow bands: walls/grid_band.hpp).
// Walls marked `rotating` turn rigidly with the blender body: particles are
// taken into the body frame to query them, normals and forces come back to
// the lab frame, and the wall velocity at the contact is omega a x (x - c).
#pragma once
#include <Kokkos_Core.hpp>
#include "walls/grid_band.hpp"
#include "walls/wall_spec.hpp"

namespace tumble {

template <class Space>
struct WallSet {
  Kokkos::View<WallSpec*, Space> specs;
  // The grids as narrow bands (walls/grid_band.hpp), concatenated: every
  // grid's block slots, then the node sets of every kept block. In single
  // precision: near the surface, where contacts read it, phi is small, so
  // its float rounding is about 1e-7 of a millimetre-sized value (1e-10 m),
  // far below any overlap.
  Kokkos::View<int*, Space> band_slot;
  Kokkos::View<BandNode*, Space> band_nodes;
  // Per block slot (same index): 1 when the block and its 26 neighbours
  // are all far, or outside a grid that does not contain (no point within
  // one block side of the block can touch the wall; walls/wall_candidates).
  Kokkos::View<unsigned char*, Space> band_deep_far;
  int count = 0;
};

}  // namespace tumble

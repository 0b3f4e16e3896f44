// geometry/material_volume: how much of a vessel's free volume a set of
// solids (the baffle, the [[body]]s) takes together, each solid counted once
// where they overlap and not at all where it lies in the walls. Host only
// (OpenMP); the solids are read through their grids (grid_sampling.hpp).
#pragma once
#include <vector>

#include "geometry/sdf_grid.hpp"

namespace tumble::geometry {

// sum over the vessel grid's nodes of w [H(phi_v / h) - H(min(phi_v, phi_1,
// ..., phi_n) / h)] h^3, with free_volume's trapezoid weights w and smoothed
// Heaviside H (sdf_grid.hpp), phi_v the vessel's node value (> 0 free) and
// phi_k solid k's distance (< 0 in its material) interpolated at the node
// (sample_grid), left out beyond its node box. So free_volume(vessel) less
// this is the volume free of walls and solids alike: min(phi_v, phi_k) is
// the distance of the set outside them all (an intersection of
// complements; exact outside each solid, with an exact zero set, as the
// vessel-with-baffle solid is), and its smoothed volume keeps free_volume's
// second order. Only the nodes in the solids' node boxes are visited. A
// solid's grid must reach ~4 h beyond its material (voxelise with that
// margin), or its edge cuts the step. No solids: 0.
double volume_taken(const SdfGrid& vessel, const std::vector<const SdfGrid*>& solids);

}  // namespace tumble::geometry

// tests/support/tote_grid: the default tote walls (SPEC.md section 2)
// voxelised into a 2 mm signed-distance grid (positive inside the vessel),
// as a grid wall and sampled on the host by the geometry library, for tests
// whose own source nvcc compiles. Plain header (no Eigen, no Kokkos): the
// implementation, tote_grid.cpp, is host-only.
#pragma once
#include <vector>

#include "core/vec3.hpp"
#include "geometry/grid_sampling.hpp"
#include "model/wall_input.hpp"

namespace tumble::test {

// The default tote's dimensions (geometry::ToteParams), m.
struct ToteSize {
  double bin_width;      // side of the square bin section
  double bin_height;     // lid at z = bin_height
  double hopper_height;  // outlet at z = -hopper_height
};
ToteSize default_tote_size();

// The grid as a containment grid wall named "tote" (not rotating, material
// 0); voxelised once in the process.
const WallInput& tote_grid_wall();

// geometry::sample (geometry/sdf_grid.hpp, host) of that grid at each point.
std::vector<geometry::GridSample> sample_tote_grid_on_host(const std::vector<Vec3>& points);

}  // namespace tumble::test

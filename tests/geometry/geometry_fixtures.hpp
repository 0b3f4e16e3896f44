// Shared by the geometry tests: grids that several test cases read (built
// once per test run) and the scratch directory.
#pragma once
#include "tumble/source_paths.hpp"
#include <filesystem>
#include <string>

#include "geometry/baffle.hpp"
#include "geometry/sdf_grid.hpp"
#include "geometry/tote_blender.hpp"

namespace tumble::geometry::testing {

// 5 cells of margin: the smoothed Heaviside of free_volume() needs the walls
// to extend >= 4 h past the cavity (erfc(4) = 1.5e-8).
inline constexpr double grid_margin_cells = 5.0;

// The default tote's walls at 1 mm (21.5 M nodes, 0.7 GB).
inline const SdfGrid& tote_grid_1mm() {
  static const SdfGrid g = voxelise(*make_tote_walls(ToteParams{}), tote_bounds(ToteParams{}), 1e-3,
                                    grid_margin_cells * 1e-3);
  return g;
}

inline const SdfGrid& baffle_grid_1mm() {
  static const SdfGrid g = voxelise(*make_baffle(BaffleParams{}), baffle_bounds(BaffleParams{}), 1e-3,
                                    grid_margin_cells * 1e-3);
  return g;
}

// A fresh, empty directory under TUMBLE_TEST_TMP.
inline std::string scratch_dir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(TUMBLE_TEST_TMP) / "geometry" / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

}  // namespace tumble::geometry::testing

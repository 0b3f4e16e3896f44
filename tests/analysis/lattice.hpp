// tests/analysis/lattice: particle layouts whose cell membership is exact.
// Points sit at (i + 1/2) a with a a power of two, so every coordinate and
// every cell boundary is exactly representable and no point lies on a
// boundary: the expected indices follow from counting alone.
#pragma once
#include <array>
#include <vector>

#include "analysis/axis_frame.hpp"

namespace tumble::analysis::test {

// n^3 points at ((i + 1/2) a, (j + 1/2) a, (k + 1/2) a), i fastest.
inline std::vector<Vec3> cube_lattice(int n, double a) {
  std::vector<Vec3> p;
  p.reserve(static_cast<std::size_t>(n) * n * n);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) p.push_back({(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a});
  return p;
}

// Lattice index along x, y, z of point number `index` of cube_lattice(n, .).
inline std::array<int, 3> lattice_index(std::size_t index, int n) {
  const int i = static_cast<int>(index % n);
  const int j = static_cast<int>((index / n) % n);
  const int k = static_cast<int>(index / (static_cast<std::size_t>(n) * n));
  return {i, j, k};
}

}  // namespace tumble::analysis::test

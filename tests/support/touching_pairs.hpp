// tests/support/touching_pairs: how many particle pairs overlap, by brute
// force from the downloaded positions and radii, with the engine's own test
// (|d|^2 < (R_i + R_j)^2, contacts/pair_entry.hpp): an independent count to
// hold the neighbour list and the contact log against.
#pragma once
#include "integration/checkpoint_data.hpp"

namespace tumble::test {

inline int touching_pairs(const HostParticles& h) {
  int touching = 0;
  for (int i = 0; i < h.n; ++i)
    for (int j = i + 1; j < h.n; ++j) {
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double d = h.x[3 * j + k] - h.x[3 * i + k];
        d2 += d * d;
      }
      const double sum = h.radius[i] + h.radius[j];
      touching += d2 < sum * sum;
    }
  return touching;
}

}  // namespace tumble::test

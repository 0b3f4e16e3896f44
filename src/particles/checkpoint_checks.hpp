// particles/checkpoint_checks: the particle and wall arrays of a checkpoint
// checked before anything indexes with them (host arrays, no Kokkos).
// Simulation::restore calls it before uploading; the checkpoint fuzzer
// (tests/fuzz/checkpoint_reader_fuzz.cpp) calls it on damaged files.
#pragma once
#include "particles/state_arrays.hpp"

namespace tumble {

// For n particles of a case with `materials` particle materials and
// `walls` walls: ids a permutation of 0..n-1, every material one of the
// case's, species not negative, every array of the size the case implies,
// every real value finite (a NaN position, history or build position would
// run on silently wrong, or hang a cell search), radii, inverse masses and
// inverse inertias positive. Throws std::runtime_error naming the array,
// the element and what is wrong.
void check_particle_arrays(const StateArrays& a, int n, int materials, int walls);

}  // namespace tumble

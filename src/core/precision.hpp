// core/precision: the storage type StateReal of what each step recomputes
// (forces, torques, contact histories), chosen at build time (CMake option
// TUMBLE_PRECISION). "double"
// stores everything in double. "mixed" stores forces (with the rolling
// magnitude), torques, 1/I, the contact histories and the half list's
// per-entry results in float, and keeps in double what sets the contact
// geometry or accumulates step by step: positions (and radii, in the same
// record), velocities and spins (with the inverse mass and the material in
// their records), the positions at the list build, time, and all contact
// arithmetic, which loads the floats and computes in double. Why: the GPU
// step is bound by the bytes it moves (benchmarks/RESULTS.md); a 4 mm bead's
// overlap is 1e-6 of the tote's size, below float's resolution of a position
// there (about 2e-8 m), so positions cannot be float. docs/physics.md lists
// what changes.
//
// LawReal: the contact law's arithmetic (laws/, the kernels' LawGeometry),
// float in a mixed build that enables CUDA (TUMBLE_LAW_PRECISION=auto, the
// default) or sets TUMBLE_LAW_PRECISION=float, double otherwise; in float
// the law runs on the pair's geometry computed in double from the positions
// and rounded once. Why it follows the backends: on an H100 the float law
// made the study case 18 % faster than double and 10 % faster than mixed
// with the law in double (its square roots, divisions and multiply-adds
// issue far faster there), while on the 2-core CPU it made the pair kernel
// 22 % slower (the conversions cost more than float saves);
// benchmarks/RESULTS.md, 2026-12-24. One type per build: a CUDA mixed
// build's CPU backends run the float law too.
#pragma once

namespace tumble {

#if defined(TUMBLE_MIXED_PRECISION) && TUMBLE_MIXED_PRECISION
using StateReal = float;
#if defined(TUMBLE_FLOAT_LAW) && TUMBLE_FLOAT_LAW
using LawReal = float;
inline constexpr const char* precision_name = "mixed, law in float";
#else
using LawReal = double;
inline constexpr const char* precision_name = "mixed";
#endif
#else
using StateReal = double;
using LawReal = double;
inline constexpr const char* precision_name = "double";
#endif

}  // namespace tumble

// support/precision: test tolerances that follow the build's state
// precision (core/precision.hpp). In a "mixed" build forces, torques and
// contact histories pass through float storage, so a figure read back from
// the state carries a relative rounding of float's epsilon (1.2e-7) where a
// double build is exact to the last bits; a comparison that is `tol` in a
// double build is at least a few such roundings in a mixed one.
#pragma once
#include <algorithm>
#include <limits>

#include "core/precision.hpp"

namespace tumble::test {

// One rounding of a value stored in the state's precision, relative: the
// epsilon of StateReal.
inline constexpr double stored_rounding = std::numeric_limits<StateReal>::epsilon();
inline constexpr bool mixed_precision = sizeof(StateReal) < sizeof(double);

// `tol`, or at least `roundings` roundings of `rounding` where `in_float`.
constexpr double at_least_roundings(bool in_float, double tol, double roundings, double rounding) {
  return in_float ? std::max(tol, roundings * rounding) : tol;
}

// `tol` in a double build; in a mixed build at least `roundings` roundings.
constexpr double state_tolerance(double tol, double roundings = 4.0) {
  return at_least_roundings(mixed_precision, tol, roundings, stored_rounding);
}

// The contact law's arithmetic (LawReal, core/precision.hpp): a mixed build
// runs the law in float on a geometry computed in double and rounded once,
// so what the law returns (forces, the logged normal and overlap) carries a
// relative error of a few float roundings, up to a few tens along its chain
// of roots and products, where a double build is exact to the last bits.
inline constexpr double law_rounding = std::numeric_limits<LawReal>::epsilon();
inline constexpr bool law_in_float = sizeof(LawReal) < sizeof(double);

// `tol` in a double build; with the law in float at least `roundings` of its roundings.
constexpr double law_tolerance(double tol, double roundings = 16.0) {
  return at_least_roundings(law_in_float, tol, roundings, law_rounding);
}

}  // namespace tumble::test

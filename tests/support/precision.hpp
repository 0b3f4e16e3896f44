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

// `tol` in a double build; in a mixed build at least `roundings` roundings.
constexpr double state_tolerance(double tol, double roundings = 4.0) {
  return mixed_precision ? std::max(tol, roundings * stored_rounding) : tol;
}

}  // namespace tumble::test

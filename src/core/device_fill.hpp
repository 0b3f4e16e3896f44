// core/device_fill: setting the first rows of a device array to one value
// without waiting for the device. Why: Kokkos 3.4's deep_copy(view, value)
// fences before and after the fill (Kokkos_CopyViews.hpp), so each one in a
// list build was a wait for every kernel launched before it; a list build
// had five. A parallel_for is queued behind the kernels before it like any
// other and the host goes on.
#pragma once
#include <Kokkos_Core.hpp>

namespace tumble {

// v(0) .. v(count - 1) = value (a rank-1 view), queued on v's space.
template <class View>
void fill_rows(const View& v, int count, typename View::const_value_type value) {
  using Space = typename View::execution_space;
  Kokkos::parallel_for(
      "tumble::fill_rows", Kokkos::RangePolicy<Space>(0, count), KOKKOS_LAMBDA(int i) { v(i) = value; });
}

// v() = value (a rank-0 view), queued on v's space.
template <class View>
void fill_scalar(const View& v, typename View::const_value_type value) {
  using Space = typename View::execution_space;
  Kokkos::parallel_for(
      "tumble::fill_scalar", Kokkos::RangePolicy<Space>(0, 1), KOKKOS_LAMBDA(int) { v() = value; });
}

}  // namespace tumble

// contacts/box_bounds: the bounding box of the particle centres, all three
// axes in one reduction. Why: each reduction whose result the host reads
// is a wait for the device, and the cell grid used one per axis, three
// waits in every list build (about 12 us of kernel each on an H100, and a
// round trip each on top, 2026-12-22, benchmarks/RESULTS.md). Minima and
// maxima are exact whatever the order of the joins, so the box is the one
// the three reductions found, to the bit.
#pragma once
#include <Kokkos_Core.hpp>

namespace tumble {

struct Box {
  double lo[3], hi[3];
};

// A Kokkos reducer of Box (the interface of Kokkos::MinMax, on three axes).
// A coordinate that is NaN changes neither bound, as with Kokkos::MinMax.
struct BoxBounds {
  using reducer = BoxBounds;
  using value_type = Box;
  using result_view_type = Kokkos::View<value_type, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>;

  result_view_type value;

  KOKKOS_INLINE_FUNCTION explicit BoxBounds(value_type& v) : value(&v) {}

  KOKKOS_INLINE_FUNCTION void join(value_type& dest, const value_type& src) const {
    for (int k = 0; k < 3; ++k) {
      if (src.lo[k] < dest.lo[k]) dest.lo[k] = src.lo[k];
      if (src.hi[k] > dest.hi[k]) dest.hi[k] = src.hi[k];
    }
  }
  KOKKOS_INLINE_FUNCTION void join(volatile value_type& dest, const volatile value_type& src) const {
    for (int k = 0; k < 3; ++k) {
      if (src.lo[k] < dest.lo[k]) dest.lo[k] = src.lo[k];
      if (src.hi[k] > dest.hi[k]) dest.hi[k] = src.hi[k];
    }
  }
  KOKKOS_INLINE_FUNCTION void init(value_type& v) const {
    for (int k = 0; k < 3; ++k) {
      v.lo[k] = Kokkos::reduction_identity<double>::min();
      v.hi[k] = Kokkos::reduction_identity<double>::max();
    }
  }
  KOKKOS_INLINE_FUNCTION value_type& reference() const { return *value.data(); }
  KOKKOS_INLINE_FUNCTION result_view_type view() const { return value; }
  KOKKOS_INLINE_FUNCTION bool references_scalar() const { return true; }
};

// The box of rows 0 .. n-1 of x (x(i, 0..2) the centre of particle i).
template <class Space, class Positions>
Box particle_box(const Positions& x, int n) {
  Box box;
  Kokkos::parallel_reduce(
      "tumble::CellGrid::bounds", Kokkos::RangePolicy<Space>(0, n),
      KOKKOS_LAMBDA(int i, Box& b) {
        for (int k = 0; k < 3; ++k) {
          const double u = x(i, k);
          if (u < b.lo[k]) b.lo[k] = u;
          if (u > b.hi[k]) b.hi[k] = u;
        }
      },
      BoxBounds(box));
  return box;
}

}  // namespace tumble

// particles/particle_transfer: the particle state to and from named host
// arrays (particles/state_arrays), driven by the field table of
// particle_state.hpp: one whole-array copy per device array, then the
// columns of each field. Used for output, checkpoints and restores; never
// inside the time loop.
#pragma once
#include <Kokkos_Core.hpp>
#include <cstdint>
#include <string>
#include <type_traits>

#include "particles/particle_state.hpp"
#include "particles/state_arrays.hpp"

namespace tumble {
namespace detail {

// Element (i, k) of a host View of rank 1 (k ignored) or 2, as stored.
template <class HostView>
auto& element(const HostView& h, int i, int k) {
  if constexpr (HostView::rank == 1) {
    (void)k;
    return h(i);
  } else {
    return h(i, k);
  }
}

template <class T, class HostView>
NamedTable<T> columns_of(const HostView& h, const ParticleField& f, int n) {
  NamedTable<T> t;
  t.cols = f.count;
  t.values.resize(static_cast<std::size_t>(n) * f.count);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < f.count; ++k) t.values[std::size_t(i) * f.count + k] = static_cast<T>(element(h, i, f.first + k));
  return t;
}

template <class T, class HostView>
void set_columns(const HostView& h, const ParticleField& f, const NamedTable<T>& t, int n) {
  using Stored = typename HostView::non_const_value_type;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < f.count; ++k) element(h, i, f.first + k) = static_cast<Stored>(t.values[std::size_t(i) * f.count + k]);
}

}  // namespace detail

// Every field of `p` into `out`, under its field-table name.
template <class Space>
void download_fields(const ParticleState<Space>& p, StateArrays& out) {
  p.for_each_array([&](ParticleArray which, const auto& view) {
    const auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
    for (const ParticleField& f : particle_fields) {
      if (f.array != which) continue;
      if (f.type == FieldType::real) out.reals[f.name] = detail::columns_of<double>(h, f, p.n);
      else if (f.type == FieldType::int32) out.int32s[f.name] = detail::columns_of<std::int32_t>(h, f, p.n);
      else out.int64s[f.name] = detail::columns_of<std::int64_t>(h, f, p.n);
    }
  });
}

// Every field of `p` from `in` (each must be present with p.n rows); throws
// std::runtime_error naming a missing or misshapen field.
template <class Space>
void upload_fields(const ParticleState<Space>& p, const StateArrays& in) {
  const auto rows = static_cast<std::size_t>(p.n);
  p.for_each_array([&](ParticleArray which, const auto& view) {
    auto h = Kokkos::create_mirror_view(view);
    for (const ParticleField& f : particle_fields) {
      if (f.array != which) continue;
      if (f.type == FieldType::real) detail::set_columns(h, f, in.real(f.name, rows, f.count), p.n);
      else if (f.type == FieldType::int32) detail::set_columns(h, f, in.int32(f.name, rows, f.count), p.n);
      else detail::set_columns(h, f, in.int64(f.name, rows, f.count), p.n);
    }
    Kokkos::deep_copy(view, h);
  });
}

}  // namespace tumble

// core/backend: choosing an enabled Kokkos execution space at run time and
// calling a templated function with it. This is how one build runs the same
// solver on CUDA, OpenMP or Serial (`tumble --backend ...`).
#pragma once
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "core/error.hpp"
#include "tumble/backend_list.hpp"

namespace tumble {

template <class ExecSpace>
const char* backend_name();
template <> inline const char* backend_name<Kokkos::Serial>() { return "serial"; }
#ifdef KOKKOS_ENABLE_OPENMP
template <> inline const char* backend_name<Kokkos::OpenMP>() { return "openmp"; }
#endif
#ifdef KOKKOS_ENABLE_CUDA
template <> inline const char* backend_name<Kokkos::Cuda>() { return "cuda"; }
#endif

// Whether Space runs on the host (Serial, OpenMP) rather than a GPU: the
// kernels' policies and the list layout differ between the two.
template <class Space>
inline constexpr bool runs_on_host = std::is_same<typename Space::memory_space, Kokkos::HostSpace>::value;

// Name of the default backend: the first (fastest) enabled one.
inline std::string default_backend() { return enabled_backend_names[0]; }

// Throws InputError naming the enabled backends unless `name` is one of them.
inline void check_backend_name(const std::string& name) {
  std::string known;
  for (auto n : enabled_backend_names) {
    if (name == n) return;
    known += std::string(known.empty() ? "" : ", ") + n;
  }
  throw InputError("unknown or disabled backend '" + name + "' (this build has: " + known + ")");
}

// Calls f.template operator()<ExecSpace>() for the backend called `name`.
template <class F, std::size_t I = 0>
decltype(auto) with_backend(const std::string& name, F&& f) {
  if constexpr (I + 1 == std::tuple_size<EnabledBackends>::value) {
    check_backend_name(name);  // the last enabled backend, or no backend at all
    return f.template operator()<std::tuple_element_t<I, EnabledBackends>>();
  } else {
    using Space = std::tuple_element_t<I, EnabledBackends>;
    if (name == backend_name<Space>()) return f.template operator()<Space>();
    return with_backend<F, I + 1>(name, std::forward<F>(f));
  }
}

}  // namespace tumble

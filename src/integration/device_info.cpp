// integration/device_info: see device_info.hpp.
#include "integration/device_info.hpp"

#include <Kokkos_Core.hpp>
#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>

#include "core/backend.hpp"

namespace tumble {
namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown CPU";
}

struct Describe {
  template <class Space>
  std::string operator()() const {
#ifdef KOKKOS_ENABLE_CUDA
    if constexpr (std::is_same_v<Space, Kokkos::Cuda>) {
      cudaDeviceProp prop;
      const int device = Space().cuda_device();
      if (cudaGetDeviceProperties(&prop, device) == cudaSuccess)
        return std::string(prop.name) + " (device " + std::to_string(device) + ")";
      return "CUDA device " + std::to_string(device);
    }
#endif
    return cpu_model() + ", " + std::to_string(Space().concurrency()) + " thread" +
           (Space().concurrency() == 1 ? "" : "s");
  }
};

struct FreeMemory {
  template <class Space>
  double operator()() const {
#ifdef KOKKOS_ENABLE_CUDA
    if constexpr (std::is_same_v<Space, Kokkos::Cuda>) {
      std::size_t free = 0, total = 0;
      if (cudaMemGetInfo(&free, &total) == cudaSuccess) return static_cast<double>(free);
    }
#endif
    return 0.0;
  }
};

struct Bandwidth {
  std::size_t bytes;
  template <class Space>
  double operator()() const {
    const std::size_t count = std::max<std::size_t>(1, bytes / sizeof(double));
    Kokkos::View<double*, Space> a("tumble::bench::copy_a", count), b("tumble::bench::copy_b", count);
    Kokkos::deep_copy(Space(), a, 1.0);
    Kokkos::fence();
    double best = 0.0;
    for (int r = 0; r < 5; ++r) {
      Kokkos::Timer timer;
      Kokkos::deep_copy(Space(), b, a);
      Kokkos::fence();
      const double s = timer.seconds();
      if (s > 0) best = std::max(best, 2.0 * count * sizeof(double) / s);
    }
    return best;
  }
};

}  // namespace

std::vector<std::string> enabled_backends() {
  return std::vector<std::string>(std::begin(enabled_backend_names), std::end(enabled_backend_names));
}

void require_backend(const std::string& backend) { check_backend_name(backend); }

std::string device_description(const std::string& backend) { return with_backend(backend, Describe{}); }

double copy_bandwidth(const std::string& backend, std::size_t bytes) { return with_backend(backend, Bandwidth{bytes}); }

double device_free_bytes(const std::string& backend) { return with_backend(backend, FreeMemory{}); }

int gpu_count() {
#ifdef KOKKOS_ENABLE_CUDA
  int count = 0;
  if (cudaGetDeviceCount(&count) == cudaSuccess) return count;
#endif
  return 0;
}

}  // namespace tumble

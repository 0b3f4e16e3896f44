// integration/device_info: what a backend runs on, and how fast it copies
// memory, for `tumble bench` and `tumble info`. Plain interface; the Kokkos
// side is device_info.cpp.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace tumble {

// The backends of this build, fastest first ("cuda", "openmp", "serial").
std::vector<std::string> enabled_backends();
// Throws InputError naming the enabled backends unless `backend` is one.
void require_backend(const std::string& backend);

// "NVIDIA H100 80GB HBM3 (device 0)" for CUDA; the CPU model and thread
// count for OpenMP and Serial.
std::string device_description(const std::string& backend);

// Device-to-device copy bandwidth in bytes per second (bytes read plus bytes
// written, per second), the best of a few copies of `bytes` bytes in the
// backend's memory space.
double copy_bandwidth(const std::string& backend, std::size_t bytes);

// GPUs this process can see (cudaGetDeviceCount; CUDA_VISIBLE_DEVICES
// applies); 0 in a build without CUDA or where the driver finds none.
int gpu_count();

// Free device memory in bytes for a GPU backend (cudaMemGetInfo); 0 for the
// host backends (their memory is checked against /proc/meminfo elsewhere).
double device_free_bytes(const std::string& backend);

}  // namespace tumble

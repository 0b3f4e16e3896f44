// app/memory_check: refusing a case whose arrays cannot fit in this
// machine's memory before they are allocated, with what needs the memory
// and what to change, instead of growing until the system kills the run.
// Host only.
#pragma once
#include <cstddef>
#include <string>

namespace tumble::app {

// MemAvailable of /proc/meminfo in bytes (the memory the kernel can give
// without swapping); 0 when it cannot be read (then nothing is refused).
std::size_t available_memory_bytes();

// Throws InputError "<what> needs about X GiB of memory, this machine has Y
// GiB available; <fix>" when `bytes` exceeds 90 % of the available memory.
void require_memory(double bytes, const std::string& what, const std::string& fix);

}  // namespace tumble::app

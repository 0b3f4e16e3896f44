// core: the few definitions every stage shares (vector type, host/device
// markers). Nothing here allocates or knows about particles.
#pragma once

// Marks small value functions that run on host and device. Defined without
// Kokkos so that contact laws and vector maths can be unit-tested on plain
// numbers and used from host-only code.
#if defined(__CUDACC__) || defined(__HIPCC__)
#define TUMBLE_HD __host__ __device__ inline
#else
#define TUMBLE_HD inline
#endif

// model/accumulation: how contact forces are summed, and the neighbour-list
// layout they are summed over (contacts/neighbour_list.hpp).
//  deterministic: each particle sums its own contacts in a fixed order;
//                 bitwise identical for any thread count.
//  atomic:        each pair evaluated once and scattered to both particles
//                 with atomic adds; order (and rounding) varies.
// PairList (`[neighbour] list`), deterministic mode only:
//  half:      each pair stored and evaluated once; the per-entry forces are
//             gathered by each particle in a fixed order (two kernels).
//  full:      each pair stored in both rows and evaluated from both sides
//             (one kernel, twice the law evaluations).
//  automatic: half on the CPU backends (measured faster there,
//             benchmarks/RESULTS.md), full on a GPU (the layout measured
//             there so far). The atomic mode always uses the half list.
#pragma once

namespace tumble {
enum class Accumulation { deterministic, atomic };
enum class PairList { automatic, half, full };

// Whether a simulation sums over the half list: the rule above, on a host
// backend (`host`) or a GPU. One rule for the Simulation and the memory
// bound (integration/memory_estimate).
inline bool uses_half_list(Accumulation mode, PairList list, bool host) {
  return mode == Accumulation::atomic || list == PairList::half || (list == PairList::automatic && host);
}
}  // namespace tumble

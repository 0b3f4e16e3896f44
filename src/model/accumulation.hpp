// model/accumulation: how contact forces are summed (see neighbour_list.hpp).
//  deterministic: full neighbour list, each particle sums its own contacts in
//                 a fixed order; bitwise identical for any thread count.
//  atomic:        each pair evaluated once, scattered with atomic adds;
//                 half the law evaluations, order (and rounding) varies.
#pragma once

namespace tumble {
enum class Accumulation { deterministic, atomic };
}  // namespace tumble

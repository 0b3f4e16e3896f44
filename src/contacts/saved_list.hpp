// contacts/saved_list: a neighbour list as a checkpoint holds it (host
// arrays, no Kokkos), checked before anything can index with it, and
// converted between the two layouts. NeighbourList::restore uploads what
// read_saved_list returns; the checkpoint fuzzer (tests/fuzz) calls it on
// damaged files.
#pragma once
#include <vector>

#include "particles/state_arrays.hpp"

namespace tumble {

struct SavedList {
  std::vector<int> offsets, partners;  // offsets: n + 1 rising from 0; partners in 0..n-1, never the row
  std::vector<double> history;         // 3 per partner
};

// A saved list (offsets, partners, history of rows 0..n-1) in the other
// layout, converted. To half: each row keeps its entries with a higher
// partner, in their order (a full list holds every pair in both rows, the
// lower row's entry seen from the lower particle). To full: every row gets
// its own entries and the mirrors of the entries whose partner it is, with
// negated history, by ascending partner.
SavedList convert_saved_list(const SavedList& in, int n, bool to_half);

// The list of the arrays list_offsets, list_partners and list_history for n
// particles, checked: offsets rising from 0 to the partner count, every
// partner in range and not its row, three history values per partner. In
// the half layout when `half`, else the full one, converted only when the
// saved layout differs (a same-layout resume continues bit for bit).
// Throws std::runtime_error naming the array and what is wrong.
SavedList read_saved_list(const StateArrays& in, int n, bool half);

}  // namespace tumble

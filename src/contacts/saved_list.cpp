// contacts/saved_list: see saved_list.hpp.
#include "contacts/saved_list.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <utility>

namespace tumble {

SavedList convert_saved_list(const SavedList& in, int n, bool to_half) {
  SavedList out;
  out.offsets.assign(std::size_t(n) + 1, 0);
  if (to_half) {
    for (int i = 0; i < n; ++i) {
      for (int e = in.offsets[i]; e < in.offsets[i + 1]; ++e) {
        if (in.partners[e] <= i) continue;
        out.partners.push_back(in.partners[e]);
        out.history.insert(out.history.end(), in.history.begin() + 3 * e, in.history.begin() + 3 * e + 3);
      }
      out.offsets[i + 1] = static_cast<int>(out.partners.size());
    }
    return out;
  }
  std::vector<std::vector<std::pair<int, std::array<double, 3>>>> rows(n);
  for (int i = 0; i < n; ++i)
    for (int e = in.offsets[i]; e < in.offsets[i + 1]; ++e) {
      const int j = in.partners[e];
      const std::array<double, 3> h{in.history[3 * e], in.history[3 * e + 1], in.history[3 * e + 2]};
      rows[i].push_back({j, h});
      rows[j].push_back({i, {-h[0], -h[1], -h[2]}});
    }
  for (int i = 0; i < n; ++i) {
    std::sort(rows[i].begin(), rows[i].end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [j, h] : rows[i]) {
      out.partners.push_back(j);
      out.history.insert(out.history.end(), h.begin(), h.end());
    }
    out.offsets[i + 1] = static_cast<int>(out.partners.size());
  }
  return out;
}

SavedList read_saved_list(const StateArrays& in, int n, bool half) {
  SavedList saved;
  saved.offsets = in.int32("list_offsets", static_cast<std::size_t>(n) + 1, 1).values;
  saved.partners = in.int32("list_partners", StateArrays::any_rows, 1).values;
  const int count = static_cast<int>(saved.partners.size());
  const auto& off = saved.offsets;
  const auto& part = saved.partners;
  if (off[0] != 0 || off[n] != count)
    throw std::runtime_error("list_offsets run from " + std::to_string(off[0]) + " to " + std::to_string(off[n]) +
                             ", expected 0 to " + std::to_string(count) + " (the number of list_partners)");
  // Every offset first: a row may only be walked once all offsets are known
  // to rise to the partner count (offsets 0, 5, 3 with 3 partners would
  // send row 0 past the end; found by tests/fuzz/checkpoint_reader_fuzz).
  for (int i = 0; i < n; ++i)
    if (off[i + 1] < off[i]) throw std::runtime_error("list_offsets fall at row " + std::to_string(i));
  bool has_lower = false;  // a full list, or one that must be read as one
  for (int i = 0; i < n; ++i) {
    for (int e = off[i]; e < off[i + 1]; ++e) {
      if (part[e] < 0 || part[e] >= n || part[e] == i)
        throw std::runtime_error("list_partners[" + std::to_string(e) + "] = " + std::to_string(part[e]) +
                                 " is not a partner of row " + std::to_string(i) + " of " + std::to_string(n));
      has_lower = has_lower || part[e] < i;
    }
  }
  saved.history = in.real("list_history", std::size_t(count), 3).values;
  // A half list has no partner below its row; a full list of any contact
  // has one.
  if (half ? has_lower : !has_lower && count > 0) saved = convert_saved_list(saved, n, half);
  return saved;
}

}  // namespace tumble

#include "analysis/cell_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace tumble::analysis::detail {

void validate_input(const Positions& positions, const std::vector<int>& species,
                    const CellSpec& cells) {
  if (positions.size() != species.size())
    throw std::invalid_argument("mixing index: " + std::to_string(positions.size()) +
                                " positions but " + std::to_string(species.size()) + " species");
  if (!std::isfinite(cells.cell_size) || !(cells.cell_size > 0.0))
    throw std::invalid_argument("mixing index: cell_size must be a positive number of metres, got " +
                                std::to_string(cells.cell_size));
  if (cells.min_particles < 1)
    throw std::invalid_argument("mixing index: min_particles must be at least 1, got " +
                                std::to_string(cells.min_particles));
  for (std::size_t i = 0; i < species.size(); ++i) {
    if (species[i] != 0 && species[i] != 1)
      throw std::invalid_argument("mixing index: particle " + std::to_string(i) + " has species " +
                                  std::to_string(species[i]) + " (must be 0 = A or 1 = B)");
    for (double c : positions[i])
      if (!std::isfinite(c))
        throw std::invalid_argument("mixing index: particle " + std::to_string(i) +
                                    " has a non-finite position");
  }
}

std::int64_t cell_index(double offset, double cell_size) {
  // Compare before dividing: offset / cell_size may overflow for a tiny cell.
  if (std::fabs(offset) / kMaxCellsPerSide >= cell_size)
    throw std::invalid_argument("mixing index: cell_size " + std::to_string(cell_size) +
                                " m is too small for a particle " + std::to_string(offset) +
                                " m from the grid origin (more than 2^20 - 1 cells along one direction)");
  return static_cast<std::int64_t>(std::floor(offset / cell_size));
}

std::int64_t pack_cell(std::int64_t qx, std::int64_t qy, std::int64_t qz) {
  constexpr std::int64_t shift = 1 << 20;  // maps [-(2^20-1), 2^20-1] into [1, 2^21)
  constexpr std::int64_t base = std::int64_t{1} << 21;
  return (qx + shift) + base * ((qy + shift) + base * (qz + shift));
}

IndexResult index_from_cells(const std::vector<std::int64_t>& cell_of_particle,
                             const std::vector<int>& species, const CellSpec& cells) {
  IndexResult r{};
  r.cell_size = cells.cell_size;
  r.status = IndexStatus::ok;
  const std::size_t n = cell_of_particle.size();
  if (n == 0) {
    r.status = IndexStatus::no_usable_cells;
    return r;
  }

  // Sorting by key makes the summation order, hence the rounding, independent
  // of particle order and thread count.
  std::vector<std::pair<std::int64_t, int>> keyed(n);
  std::size_t count_a = 0;
  for (std::size_t i = 0; i < n; ++i) {
    keyed[i] = {cell_of_particle[i], species[i]};
    if (species[i] == 0) ++count_a;
  }
  std::sort(keyed.begin(), keyed.end());
  const double p = static_cast<double>(count_a) / static_cast<double>(n);
  r.p = p;

  double weighted_sq = 0.0;  // sum_i n_i (c_i - P)^2
  double particles_used = 0.0;
  for (std::size_t begin = 0; begin < n;) {
    std::size_t end = begin;
    int a = 0;
    while (end < n && keyed[end].first == keyed[begin].first) {
      if (keyed[end].second == 0) ++a;
      ++end;
    }
    const int count = static_cast<int>(end - begin);
    if (count < cells.min_particles) {
      ++r.cells_skipped;
    } else {
      ++r.cells_used;
      const double c = static_cast<double>(a) / count;
      weighted_sq += count * (c - p) * (c - p);
      particles_used += count;
    }
    begin = end;
  }

  if (r.cells_used == 0) {
    r.status = IndexStatus::no_usable_cells;
    return r;
  }
  r.variance = weighted_sq / particles_used;
  r.n_mean = particles_used / r.cells_used;
  if (count_a == 0 || count_a == n) {
    r.status = IndexStatus::single_species;
    return r;
  }
  // n_mean >= 1 always; s0^2 - sr^2 = s0^2 (1 - 1/n_mean) vanishes only at 1.
  if (!(r.n_mean > 1.0)) {
    r.status = IndexStatus::one_particle_per_cell;
    return r;
  }
  const double s0_sq = p * (1.0 - p);
  const double sr_sq = s0_sq / r.n_mean;
  r.lacey = (s0_sq - r.variance) / (s0_sq - sr_sq);
  r.rsd = std::sqrt(r.variance) / p;
  return r;
}

}  // namespace tumble::analysis::detail

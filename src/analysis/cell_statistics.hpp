// analysis/cell_statistics: the Lacey/RSD arithmetic once particles have been
// assigned to cells, shared by the 3-D, axial and radial indices.
#pragma once
#include <cstdint>
#include <vector>

#include "analysis/mixing_indices.hpp"

namespace tumble::analysis::detail {

// Largest |cell index| along one direction; three such indices pack into one
// int64 key (3 x 21 bits).
constexpr double kMaxCellsPerSide = 1048575.0;  // 2^20 - 1

// Throws std::invalid_argument unless the sizes match, every species is 0 or
// 1, every position is finite and the cell spec is valid.
void validate_input(const Positions& positions, const std::vector<int>& species,
                    const CellSpec& cells);

// floor(offset / cell_size) after checking it stays within kMaxCellsPerSide.
std::int64_t cell_index(double offset, double cell_size);

// Packs up to three cell indices (each |q| <= kMaxCellsPerSide) into one key.
std::int64_t pack_cell(std::int64_t qx, std::int64_t qy, std::int64_t qz);

// Lacey index and RSD (definitions in mixing_indices.hpp) from the cell key of
// every particle. The result does not depend on the order of the particles.
IndexResult index_from_cells(const std::vector<std::int64_t>& cell_of_particle,
                             const std::vector<int>& species, const CellSpec& cells);

}  // namespace tumble::analysis::detail

// analysis/mixing_indices: Lacey index and relative standard deviation of a
// binary mixture over sampling cells (SPEC.md section 4), host only.
// Particles are given in the blender's body frame; species 0 is A, 1 is B.
//
// Definitions (Lacey 1954, "Developments in the theory of particle mixing",
// J. Appl. Chem. 4:257; the RSD as reviewed by Fan, Chen & Lai 1990,
// Powder Technol. 61:255):
//   P     = fraction of A among ALL particles given (skipped cells included)
//   c_i   = fraction of A in cell i, n_i its particle count
//   s^2   = sum_i n_i (c_i - P)^2 / sum_i n_i        over the cells used
//   s0^2  = P (1 - P)                               fully segregated
//   sr^2  = P (1 - P) / n_mean,  n_mean = sum_i n_i / cells_used   random
//   M     = (s0^2 - s^2) / (s0^2 - sr^2)
//   RSD   = sqrt(s^2) / P
// Cells with fewer than min_particles particles are skipped. M is 0 for a
// segregated mixture whose cells are all pure and none is skipped, and has
// expectation 1 + 1/(N - C) for a random one (N particles in C cells).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "analysis/axis_frame.hpp"

namespace tumble::analysis {

using Positions = std::vector<Vec3>;

struct CellSpec {
  double cell_size;   // edge of a cubic cell / thickness of a slab, metres, > 0
  int min_particles;  // cells with fewer particles are skipped, >= 1
};

// Why an index could not be computed. When status != ok, lacey and rsd are 0
// and carry no meaning; the other fields are filled as far as they exist.
enum class IndexStatus {
  ok,
  no_usable_cells,        // no particles, or every cell below min_particles
  single_species,         // P = 0 or 1: s0^2 = 0, nothing to mix
  one_particle_per_cell,  // n_mean = 1: s0^2 = sr^2
};
const char* to_string(IndexStatus status);
// Throws std::invalid_argument for an unknown name.
IndexStatus index_status_from_string(const std::string& name);

struct IndexResult {
  double lacey;
  double rsd;
  double variance;  // s^2
  double p;
  double n_mean;
  int cells_used;
  int cells_skipped;  // non-empty cells below min_particles
  double cell_size;
  IndexStatus status = IndexStatus::ok;
  bool ok() const { return status == IndexStatus::ok; }
};

// All three throw std::invalid_argument for: positions/species of different
// sizes, a species other than 0 or 1, a non-finite position, cell_size <= 0
// or not finite, min_particles < 1, or a cell size so small that more than
// 2^20 - 1 cells would lie along one direction.

// Cubic cells of a grid aligned with the body axes, origin at the minimum
// corner of the particles' bounding box.
IndexResult lacey_3d(const Positions& positions, const std::vector<int>& species,
                     const CellSpec& cells);
// The same grid with a fixed origin (for example the vessel's corner), so that
// cells stay put in the body frame while the bed moves from sample to sample.
IndexResult lacey_3d(const Positions& positions, const std::vector<int>& species,
                     const CellSpec& cells, const Vec3& origin);

// Slabs perpendicular to the axis, cell_size thick, with a slab face on the
// plane through `centre` (the axial loading profile's split plane).
IndexResult lacey_axial(const Positions& positions, const std::vector<int>& species,
                        const Vec3& axis, const Vec3& centre, const CellSpec& cells);

// Square cells of the plane perpendicular to the axis on the (e1, e2)
// coordinates of make_axis_frame, with a cell corner on the axis; each cell is
// an unbounded column along the axis, so its concentration is averaged along
// the axis.
IndexResult lacey_radial(const Positions& positions, const std::vector<int>& species,
                         const Vec3& axis, const Vec3& centre, const CellSpec& cells);

struct MixingSample {
  double revolutions;
  IndexResult full, axial, radial;
  double time_s = 0.0;
};

}  // namespace tumble::analysis

#include "analysis/mixing_indices.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "analysis/cell_statistics.hpp"

namespace tumble::analysis {

const char* to_string(IndexStatus status) {
  switch (status) {
    case IndexStatus::ok: return "ok";
    case IndexStatus::no_usable_cells: return "no_usable_cells";
    case IndexStatus::single_species: return "single_species";
    case IndexStatus::one_particle_per_cell: return "one_particle_per_cell";
  }
  return "unknown";
}

IndexStatus index_status_from_string(const std::string& name) {
  for (IndexStatus s : {IndexStatus::ok, IndexStatus::no_usable_cells, IndexStatus::single_species,
                        IndexStatus::one_particle_per_cell})
    if (name == to_string(s)) return s;
  throw std::invalid_argument("unknown mixing index status '" + name + "'");
}

IndexResult lacey_3d(const Positions& positions, const std::vector<int>& species,
                     const CellSpec& cells, const Vec3& origin) {
  detail::validate_input(positions, species, cells);
  for (double c : origin)
    if (!std::isfinite(c)) throw std::invalid_argument("mixing index: grid origin is not finite");
  std::vector<std::int64_t> key(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const Vec3& x = positions[i];
    key[i] = detail::pack_cell(detail::cell_index(x[0] - origin[0], cells.cell_size),
                               detail::cell_index(x[1] - origin[1], cells.cell_size),
                               detail::cell_index(x[2] - origin[2], cells.cell_size));
  }
  return detail::index_from_cells(key, species, cells);
}

IndexResult lacey_3d(const Positions& positions, const std::vector<int>& species,
                     const CellSpec& cells) {
  detail::validate_input(positions, species, cells);
  Vec3 lo{0.0, 0.0, 0.0};
  if (!positions.empty()) {
    lo = positions.front();
    for (const Vec3& x : positions)
      for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], x[d]);
  }
  return lacey_3d(positions, species, cells, lo);
}

namespace {

// The index over cells keyed in the axis frame (e1, e2, axis) of each particle.
template <class CellKey>
IndexResult index_in_axis_frame(const Positions& positions, const std::vector<int>& species, const Vec3& axis,
                                const Vec3& centre, const CellSpec& cells, CellKey cell_key) {
  detail::validate_input(positions, species, cells);
  const AxisFrame frame = make_axis_frame(axis, centre);
  std::vector<std::int64_t> key(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) key[i] = cell_key(to_axis_frame(frame, positions[i]));
  return detail::index_from_cells(key, species, cells);
}

}  // namespace

IndexResult lacey_axial(const Positions& positions, const std::vector<int>& species,
                        const Vec3& axis, const Vec3& centre, const CellSpec& cells) {
  // Slabs perpendicular to the axis.
  return index_in_axis_frame(positions, species, axis, centre, cells, [&](const Vec3& q) {
    return detail::pack_cell(0, 0, detail::cell_index(q[2], cells.cell_size));
  });
}

IndexResult lacey_radial(const Positions& positions, const std::vector<int>& species,
                         const Vec3& axis, const Vec3& centre, const CellSpec& cells) {
  // Columns along the axis: square cells of the perpendicular plane.
  return index_in_axis_frame(positions, species, axis, centre, cells, [&](const Vec3& q) {
    return detail::pack_cell(detail::cell_index(q[0], cells.cell_size), detail::cell_index(q[1], cells.cell_size), 0);
  });
}

}  // namespace tumble::analysis

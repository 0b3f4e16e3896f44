#include "geometry/vessel.hpp"

namespace tumble::geometry {

SolidPtr make_vessel(const ToteParams& tote, const std::optional<BaffleParams>& baffle) {
  if (!baffle) return make_tote_walls(tote);
  validate_fits(*baffle, tote);
  return make_union(make_tote_walls(tote), make_baffle(*baffle));
}

BoundingBox vessel_bounds(const ToteParams& tote) { return tote_bounds(tote); }

double vessel_volume_closed_form(const ToteParams& tote, const std::optional<BaffleParams>& baffle) {
  // The shaft's end faces lie on the walls, so no baffle material is outside
  // the cavity (validate_fits guarantees it).
  if (!baffle) return tote_volume_closed_form(tote);
  validate_fits(*baffle, tote);
  return tote_volume_closed_form(tote) - baffle_volume_closed_form(*baffle);
}

}  // namespace tumble::geometry

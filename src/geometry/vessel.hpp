// geometry/vessel: what a case's particles see, the tote walls with or
// without the baffle, as one solid (positive in the free volume).
#pragma once
#include <optional>

#include "geometry/baffle.hpp"
#include "geometry/tote_blender.hpp"

namespace tumble::geometry {

// Union of the walls and, when given, the baffle (checked to fit inside the
// tote). Both are exact in the free volume, so their union is too: the
// distance to the nearest of walls and baffle (solid.hpp).
SolidPtr make_vessel(const ToteParams& tote, const std::optional<BaffleParams>& baffle);

// The region a vessel grid must cover: the cavity's box (the baffle lies
// inside it).
BoundingBox vessel_bounds(const ToteParams& tote);

// Free volume of the closed forms: tote minus the baffle's material.
double vessel_volume_closed_form(const ToteParams& tote, const std::optional<BaffleParams>& baffle);

}  // namespace tumble::geometry

// geometry/canonical_text: every geometry parameter as deterministic text,
// one "key=value" line each, numbers in %.17g (round-trips a double), in a
// fixed order. The grid cache hashes this text, so any parameter change
// gives a new cache key; adding a parameter here changes every key, which is
// the safe direction.
#pragma once
#include <optional>
#include <string>

#include "geometry/baffle.hpp"
#include "geometry/tote_blender.hpp"

namespace tumble::geometry {

std::string canonical_text(const ToteParams& p);
std::string canonical_text(const BaffleParams& p);
// The vessel: the tote's lines, then the baffle's or "baffle=none".
std::string canonical_text(const ToteParams& tote, const std::optional<BaffleParams>& baffle);

}  // namespace tumble::geometry

// config/placement_checks: the initial positions of an explicit case must
// be physical: no centre behind a plane wall, no pair overlapping by more
// than 1 % of the smaller radius (a larger overlap starts with a huge
// repulsive force, i.e. an explosion, not the intended experiment).
#pragma once
#include "config/case_file.hpp"

namespace tumble::config {

// Throws InputError naming the particle(s) and wall with their lines.
void check_placement(const CaseConfig& c);

}  // namespace tumble::config

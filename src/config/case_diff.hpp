// config/case_diff: what differs between two resolved case texts (the
// canonical text CaseConfig::text holds), for `tumble run --resume`, which
// refuses to continue a run with other physics than it started with. Host
// only, no Kokkos; works on text alone, so it needs no toml++ either.
#pragma once
#include <map>
#include <string>

namespace tumble::config {

// The resolved case as "[table] key" -> "key = value". Entries of an array of
// tables ("[[table]]") are told apart by their position ("[[table]] #i").
// The grid cache directory is left out: where grids are cached does not
// change the physics, so a resumed run may use another.
std::map<std::string, std::string> physics_entries(const std::string& case_text);

// "[table] key = new (was old)" for every changed entry, "(not in the run's
// case)" for a new one and "(missing now)" for one gone, joined by "; ";
// "" when the two cases have the same physics.
std::string case_differences(const std::string& saved, const std::string& now);

}  // namespace tumble::config

// contacts/lane_policy: the team policy of the kernels that share a
// particle's list row among vector lanes on a GPU (entry k of the row to
// lane k mod lanes), so that the lanes of a warp read consecutive entries
// of one row together instead of each thread walking its own row.
#pragma once
#include <Kokkos_Core.hpp>
#include <algorithm>

#include "core/backend.hpp"

namespace tumble {

// One particle per team member, 128 threads per GPU block; a CPU team is
// one thread (its lanes run in order).
template <class Space>
Kokkos::TeamPolicy<Space> lane_policy(int n, int lanes) {
  const int team = runs_on_host<Space> ? 1 : std::max(1, 128 / lanes);
  return Kokkos::TeamPolicy<Space>((n + team - 1) / team, team, lanes);
}

// The particle a team member of lane_policy works on (n or more: none).
template <class Member>
KOKKOS_INLINE_FUNCTION int lane_particle(const Member& m) {
  return m.league_rank() * m.team_size() + m.team_rank();
}

}  // namespace tumble

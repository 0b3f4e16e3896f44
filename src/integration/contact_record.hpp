// integration/contact_record: one contact of the last force evaluation as
// plain host data (Engine::contacts), for contacts.csv and the trajectory's
// overlap column.
#pragma once
#include <array>
#include <cstdint>

namespace tumble {

// A particle-particle contact (b >= 0, wall = -1) or a particle-wall
// contact (b = -1, wall = the wall's index in the case), seen from particle
// a (global ids; a < b for pairs).
struct ContactRecord {
  std::int64_t a = 0;
  std::int64_t b = -1;
  int wall = -1;
  double overlap = 0.0;                  // m
  double normal_force = 0.0;             // |F_n| (clipped total), N; pushes a away from b or the wall
  std::array<double, 3> tangential{};    // F_t on a, N (b feels -F_t)
  std::array<double, 3> normal{};        // unit normal from a towards b or the wall
};

}  // namespace tumble

// walls/wall_spec: the description of one wall and of the body motion, as
// plain data shared by host set-up and device kernels (no Kokkos).
#pragma once
#include "core/vec3.hpp"
#include "geometry/grid_sampling.hpp"

namespace tumble {

// Tangential-history slots per particle for its wall contacts
// (walls/wall_forces.hpp): a sphere where three planes meet touches three
// walls, and a blade may add one.
constexpr int wall_history_slots = 4;

// box and cylinder: exact solids (walls/solid_walls.hpp), a blade and the
// shaft of the baffle as walls of their own.
enum class WallKind : int { plane = 0, grid = 1, box = 2, cylinder = 3 };

struct WallSpec {
  WallKind kind = WallKind::plane;
  int material = 0;         // index into the wall-material table
  bool rotating = false;    // moves with the blender body
  bool containment = false; // particles must stay inside: leaving its grid = lost
  Vec3 point{0, 0, 0};      // plane: a point on it; box, cylinder: the centre
  Vec3 normal{0, 0, 1};     // plane: unit normal into the free side; box: first axis; cylinder: axis
  Vec3 side{1, 0, 0};       // box: second axis; cylinder: a unit vector perpendicular to the axis
  double half[3] = {0, 0, 0};  // box: half extents along normal, side, normal x side; cylinder: radius, half length
  double reach = 0;         // box, cylinder: the largest distance from the centre to the solid (set with half)
  geometry::GridShape grid{};  // grid: node layout (body frame)
  int blocks[3] = {0, 0, 0};  // grid: band blocks per axis (walls/grid_band.hpp)
  long slot_offset = 0;     // grid: first block slot in the concatenated slot array
};

// State of the rigid body motion at one instant.
struct BodyMotion {
  Mat3 rotation{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};  // body -> lab
  Vec3 axis{1, 0, 0};                                  // unit, lab frame (fixed)
  Vec3 centre{0, 0, 0};                                // point on the axis
  double omega = 0.0;                                  // rad/s
};

}  // namespace tumble

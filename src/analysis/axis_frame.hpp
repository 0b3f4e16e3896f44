// analysis/axis_frame: the coordinates the axial and radial indices and the
// pattern pictures share, so that a "radial cell" and a "radial picture" mean
// the same plane. Body frame throughout; the rotation axis is a line through
// `centre` with direction `axis`.
#pragma once
#include <array>

namespace tumble::analysis {

using Vec3 = std::array<double, 3>;

// Right-handed orthonormal frame (e1, e2, axis). e1 is the normalised
// component of the body axis least aligned with `axis` (x, then y, then z on
// ties) orthogonal to `axis`; e2 = axis x e1. The choice is fixed so that
// radial cells do not change between samples of a run.
struct AxisFrame {
  Vec3 axis;
  Vec3 e1;
  Vec3 e2;
  Vec3 centre;
};

// Throws std::invalid_argument if `axis` is zero or not finite, or `centre`
// is not finite. `axis` need not be normalised.
AxisFrame make_axis_frame(const Vec3& axis, const Vec3& centre);

// Coordinates of `p` in the frame: (along e1, along e2, along axis),
// measured from `centre`.
Vec3 to_axis_frame(const AxisFrame& frame, const Vec3& p);

double dot(const Vec3& a, const Vec3& b);
Vec3 cross(const Vec3& a, const Vec3& b);
// Throws std::invalid_argument naming `what` for a zero or non-finite vector.
Vec3 normalised(const Vec3& v, const char* what);

}  // namespace tumble::analysis

// geometry/bounding_box: an axis-aligned box in the body frame, used to say
// which region a grid must cover.
#pragma once
#include <Eigen/Core>

namespace tumble::geometry {

struct BoundingBox {
  Eigen::Vector3d lo;
  Eigen::Vector3d hi;
};

inline BoundingBox merged(const BoundingBox& a, const BoundingBox& b) {
  return {a.lo.cwiseMin(b.lo), a.hi.cwiseMax(b.hi)};
}

inline BoundingBox expanded(const BoundingBox& a, double margin) {
  const Eigen::Vector3d m = Eigen::Vector3d::Constant(margin);
  return {a.lo - m, a.hi + m};
}

inline bool contains(const BoundingBox& a, const Eigen::Vector3d& p) {
  return (p.array() >= a.lo.array()).all() && (p.array() <= a.hi.array()).all();
}

}  // namespace tumble::geometry

// The exact solid of revolution of a polygonal profile (see solid.hpp,
// make_revolved_polygon): 2-D distance to the profile's edges in the
// meridian half-plane, signed by the even-odd crossing test.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "geometry/solid.hpp"

namespace tumble::geometry {
namespace {

class RevolvedPolygon final : public Solid {
 public:
  RevolvedPolygon(const Eigen::Vector3d& centre, const Eigen::Vector3d& unit_axis, std::vector<Eigen::Vector2d> profile)
      : centre_(centre), axis_(unit_axis), v_(std::move(profile)) {}

  double distance(const Eigen::Vector3d& p) const override {
    const Eigen::Vector3d q = p - centre_;
    const double h = q.dot(axis_);
    const Eigen::Vector2d m((q - h * axis_).norm(), h);  // (rho, h): radial part as a norm, never negative
    double best = -1.0;
    bool inside = false;
    const std::size_t n = v_.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const Eigen::Vector2d& a = v_[j];
      const Eigen::Vector2d& b = v_[i];
      // Crossing test (even-odd), counting every edge, the axis ones too.
      if ((b.y() > m.y()) != (a.y() > m.y())) {
        const double x_cross = b.x() + (m.y() - b.y()) * (a.x() - b.x()) / (a.y() - b.y());
        if (m.x() < x_cross) inside = !inside;
      }
      if (a.x() == 0.0 && b.x() == 0.0) continue;  // on the axis: inside the solid, not a surface
      const Eigen::Vector2d e = b - a, w = m - a;
      const double t = std::clamp(w.dot(e) / e.squaredNorm(), 0.0, 1.0);
      const double d = (w - t * e).norm();
      if (best < 0.0 || d < best) best = d;
    }
    return inside ? -best : best;
  }

 private:
  Eigen::Vector3d centre_, axis_;
  std::vector<Eigen::Vector2d> v_;
};

}  // namespace

SolidPtr make_revolved_polygon(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
                               const std::vector<Eigen::Vector2d>& profile) {
  const auto fail = [](const std::string& what) { throw InputError("geometry: revolved polygon: " + what); };
  if (!centre.allFinite() || !axis.allFinite() || !(axis.norm() > 0.0)) fail("centre and axis must be finite, axis non-zero");
  if (profile.size() < 3) fail("the profile needs at least 3 vertices");
  double twice_area = 0.0;
  bool off_axis = false;
  for (std::size_t i = 0, j = profile.size() - 1; i < profile.size(); j = i++) {
    const Eigen::Vector2d& a = profile[j];
    const Eigen::Vector2d& b = profile[i];
    if (!b.allFinite() || b.x() < 0.0) fail("every vertex needs a finite rho >= 0");
    if ((b - a).norm() == 0.0) fail("two consecutive vertices coincide");
    if (a.x() > 0.0 || b.x() > 0.0) off_axis = true;
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  if (!off_axis || !(std::abs(twice_area) > 0.0)) fail("the profile encloses no area");
  return std::make_shared<RevolvedPolygon>(centre, axis.normalized(), profile);
}

}  // namespace tumble::geometry

// geometry/v_blender: the V-blender's exact solid, volume and surface
// (v_blender.hpp).
#include "geometry/v_blender.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/error.hpp"
#include "geometry/exact_surfaces.hpp"

namespace tumble::geometry {
namespace {

using V = Eigen::Vector3d;

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("geometry: v_blender." + what);
}

// Root s of (r0 z0 / (s + r0))^2 + (z1 / (s + 1))^2 = 1 by bisection
// (Eberly 2013, GetRoot); g is its value at s = 0.
double ellipse_root(double r0, double z0, double z1, double g) {
  const double n0 = r0 * z0;
  double s0 = z1 - 1.0, s1 = g < 0 ? 0.0 : std::hypot(n0, z1) - 1.0, s = 0.0;
  for (int i = 0; i < 200; ++i) {
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1) break;
    const double a = n0 / (s + r0), b = z1 / (s + 1.0);
    const double gs = a * a + b * b - 1.0;
    if (gs > 0) s0 = s;
    else if (gs < 0) s1 = s;
    else break;
  }
  return s;
}

class VBlenderWalls final : public Solid {
 public:
  explicit VBlenderWalls(const VBlenderParams& p)
      : r_(p.arm_radius), l_(p.arm_length), s_(std::sin(0.5 * p.angle_deg * M_PI / 180.0)),
        c_(std::cos(0.5 * p.angle_deg * M_PI / 180.0)), a_(s_, 0.0, c_) {}

  double distance(const V& p) const override {
    const V m(-p.x(), p.y(), p.z());  // arm -x is the mirror image of arm +x
    const double d = std::min(to_arm(p), to_arm(m));
    return inside_arm(p) || inside_arm(m) ? d : -d;
  }

 private:
  bool inside_arm(const V& p) const {
    const double t = p.dot(a_);
    return p.x() >= 0.0 && t <= l_ && (p - t * a_).norm() <= r_;
  }

  // Distance from p to the boundary of arm +x: its wall for x >= 0 and its cap.
  double to_arm(const V& p) const {
    const double t = p.dot(a_);
    const V radial = p - t * a_;
    const double rho = radial.norm();
    double best = std::hypot(t - l_, rho - r_);  // the cap's rim
    if (rho <= r_) best = std::min(best, std::abs(t - l_));  // the cap (wholly at x > 0, see validate)
    const bool foot_on_wall = rho > 0.0 ? (t * a_ + r_ / rho * radial).x() >= 0.0 : t * s_ + r_ * c_ >= 0.0;
    if (t <= l_ && foot_on_wall) best = std::min(best, std::abs(rho - r_));
    // The mitre ellipse in x = 0: y^2 / R^2 + z^2 / (R / s)^2 = 1.
    best = std::min(best, std::hypot(p.x(), distance_to_ellipse(p.z(), p.y(), r_ / s_, r_)));
    return best;
  }

  double r_, l_, s_, c_;
  V a_;
};

}  // namespace

double distance_to_ellipse(double u, double v, double a, double b) {
  // Eberly's algorithm in the first quadrant (the ellipse is symmetric).
  const double y0 = std::abs(u), y1 = std::abs(v);
  if (y1 > 0) {
    if (y0 > 0) {
      const double z0 = y0 / a, z1 = y1 / b, g = z0 * z0 + z1 * z1 - 1.0;
      if (g == 0) return 0.0;
      const double r0 = (a / b) * (a / b), sbar = ellipse_root(r0, z0, z1, g);
      return std::hypot(r0 * y0 / (sbar + r0) - y0, y1 / (sbar + 1.0) - y1);
    }
    return std::abs(y1 - b);
  }
  const double numer = a * y0, denom = a * a - b * b;
  if (numer < denom) {
    const double xa = numer / denom;
    return std::hypot(a * xa - y0, b * std::sqrt(std::max(0.0, 1.0 - xa * xa)));
  }
  return std::abs(y0 - a);
}

void validate(const VBlenderParams& p) {
  require(std::isfinite(p.arm_radius) && p.arm_radius > 0, "arm_radius must be > 0");
  require(std::isfinite(p.angle_deg) && p.angle_deg >= 10 && p.angle_deg <= 170, "angle_deg must be in [10, 170]");
  const double a = 0.5 * p.angle_deg * M_PI / 180.0;
  const double shortest = p.arm_radius * std::cos(a) / std::sin(a);
  require(std::isfinite(p.arm_length) && p.arm_length > shortest,
          "arm_length must be > arm_radius cot(angle_deg / 2) = " + std::to_string(shortest) +
              " m: each arm's end must clear the plane where the arms meet");
}

SolidPtr make_v_blender_walls(const VBlenderParams& p) {
  validate(p);
  return std::make_shared<VBlenderWalls>(p);
}

double v_blender_volume_closed_form(const VBlenderParams& p) {
  validate(p);
  return 2.0 * M_PI * p.arm_radius * p.arm_radius * p.arm_length;
}

BoundingBox v_blender_bounds(const VBlenderParams& p) {
  const double a = 0.5 * p.angle_deg * M_PI / 180.0, s = std::sin(a), c = std::cos(a);
  const double r = p.arm_radius, l = p.arm_length;
  const double x = l * s + r * c;
  return {V(-x, -r, -r / s), V(x, r, l * c + r * s)};
}

double v_blender_axis_height(const VBlenderParams& p) {
  return 0.5 * p.arm_length * std::cos(0.5 * p.angle_deg * M_PI / 180.0);
}

SurfaceMesh v_blender_surface(const VBlenderParams& p) {
  validate(p);
  const double a = 0.5 * p.angle_deg * M_PI / 180.0, s = std::sin(a), c = std::cos(a);
  const double r = p.arm_radius, l = p.arm_length;
  const V axis(s, 0, c), u(c, 0, -s), w(0, 1, 0);
  constexpr int n = 96;
  SurfaceMesh m;
  for (int mirror = 1; mirror >= -1; mirror -= 2) {
    const auto placed = [&](const V& q) { return V(mirror * q.x(), q.y(), q.z()); };
    const auto dir = [&](int k) {
      const double t = 2.0 * M_PI * k / n;
      return V(std::cos(t) * u + std::sin(t) * w);
    };
    // Where the generator at angle k meets the mitre plane x = 0.
    const auto on_mitre = [&](int k) {
      const V d = dir(k);
      const double t0 = -r * d.x() / s;
      return V(t0 * axis + r * d);
    };
    std::vector<V> cap;
    for (int k = 0; k < n; ++k) {
      const V d0 = dir(k), d1 = dir(k + 1);
      const V inward = placed(-(d0 + d1));
      add_polygon(m, {placed(on_mitre(k)), placed(on_mitre(k + 1)), placed(l * axis + r * d1), placed(l * axis + r * d0)},
                  inward);
      cap.push_back(placed(l * axis + r * d0));
    }
    add_polygon(m, cap, placed(-axis));
  }
  return m;
}

}  // namespace tumble::geometry

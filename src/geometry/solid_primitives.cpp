// Exact signed distances of the primitive solids (see solid.hpp).
#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "geometry/solid.hpp"

namespace tumble::geometry {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("geometry: " + what);
}

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

class HalfSpace final : public Solid {
 public:
  HalfSpace(const Eigen::Vector3d& point, const Eigen::Vector3d& unit_normal)
      : point_(point), n_(unit_normal) {}
  double distance(const Eigen::Vector3d& p) const override { return (p - point_).dot(n_); }

 private:
  Eigen::Vector3d point_, n_;
};

class Box final : public Solid {
 public:
  Box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, const Eigen::Matrix3d& rotation)
      : centre_(centre), half_(half), rt_(rotation.transpose()) {}
  double distance(const Eigen::Vector3d& p) const override {
    const Eigen::Vector3d q = (rt_ * (p - centre_)).cwiseAbs() - half_;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  }

 private:
  Eigen::Vector3d centre_, half_;
  Eigen::Matrix3d rt_;
};

class Cylinder final : public Solid {
 public:
  Cylinder(const Eigen::Vector3d& centre, const Eigen::Vector3d& unit_axis, double radius,
           double length)
      : centre_(centre), axis_(unit_axis), radius_(radius), half_length_(0.5 * length) {}
  double distance(const Eigen::Vector3d& p) const override {
    const Eigen::Vector3d q = p - centre_;
    const double h = q.dot(axis_);
    // The radial part as a vector norm, not sqrt(|q|^2 - h^2), which can go
    // negative by rounding.
    const double rho = (q - h * axis_).norm();
    const double dr = rho - radius_, dh = std::abs(h) - half_length_;
    const double outside = std::hypot(std::max(dr, 0.0), std::max(dh, 0.0));
    return outside + std::min(std::max(dr, dh), 0.0);
  }

 private:
  Eigen::Vector3d centre_, axis_;
  double radius_, half_length_;
};

class Transformed final : public Solid {
 public:
  Transformed(SolidPtr s, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation)
      : s_(std::move(s)), rt_(rotation.transpose()), t_(translation) {}
  double distance(const Eigen::Vector3d& p) const override { return s_->distance(rt_ * (p - t_)); }

 private:
  SolidPtr s_;
  Eigen::Matrix3d rt_;
  Eigen::Vector3d t_;
};

void require_rotation(const Eigen::Matrix3d& r, const std::string& who) {
  require(r.allFinite() && (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-9 &&
              r.determinant() > 0.0,
          who + ": rotation must be orthonormal with determinant +1");
}

}  // namespace

Eigen::Vector3d numerical_gradient(const Solid& s, const Eigen::Vector3d& p, double step) {
  Eigen::Vector3d g;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[a] = step;
    g[a] = (s.distance(p + e) - s.distance(p - e)) / (2.0 * step);
  }
  return g;
}

SolidPtr make_half_space(const Eigen::Vector3d& point, const Eigen::Vector3d& outward_normal) {
  const double len = outward_normal.norm();
  require(finite(point) && std::isfinite(len) && len > 0.0,
          "half space: the normal must be finite and non-zero");
  return std::make_shared<HalfSpace>(point, outward_normal / len);
}

SolidPtr make_box(const Eigen::Vector3d& centre, const Eigen::Vector3d& half_extents,
                  const Eigen::Matrix3d& rotation) {
  require(finite(centre), "box: centre must be finite");
  require(finite(half_extents) && (half_extents.array() > 0.0).all(),
          "box: half extents must be positive");
  require_rotation(rotation, "box");
  return std::make_shared<Box>(centre, half_extents, rotation);
}

SolidPtr make_plate(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal,
                    const Eigen::Vector3d& u, double half_u, double half_v, double thickness) {
  const double nlen = normal.norm();
  require(std::isfinite(nlen) && nlen > 0.0, "plate: the normal must be finite and non-zero");
  const Eigen::Vector3d n = normal / nlen;
  const Eigen::Vector3d u_perp = u - u.dot(n) * n;
  const double ulen = u_perp.norm();
  require(std::isfinite(ulen) && ulen > 1e-12 * std::max(u.norm(), 1.0),
          "plate: the in-plane direction must not be parallel to the normal");
  require(half_u > 0.0 && half_v > 0.0 && thickness > 0.0,
          "plate: half_u, half_v and thickness must be positive");
  const Eigen::Vector3d e1 = u_perp / ulen;
  Eigen::Matrix3d r;
  r.col(0) = e1;
  r.col(1) = n.cross(e1);
  r.col(2) = n;
  return make_box(centre, Eigen::Vector3d(half_u, half_v, 0.5 * thickness), r);
}

SolidPtr make_cylinder(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius,
                       double length) {
  const double alen = axis.norm();
  require(finite(centre) && std::isfinite(alen) && alen > 0.0,
          "cylinder: centre must be finite and the axis non-zero");
  require(std::isfinite(radius) && radius > 0.0 && std::isfinite(length) && length > 0.0,
          "cylinder: radius and length must be positive");
  return std::make_shared<Cylinder>(centre, axis / alen, radius, length);
}

SolidPtr make_transformed(SolidPtr s, const Eigen::Matrix3d& rotation,
                          const Eigen::Vector3d& translation) {
  require(s != nullptr, "transform of a null solid");
  require_rotation(rotation, "transform");
  require(finite(translation), "transform: translation must be finite");
  return std::make_shared<Transformed>(std::move(s), rotation, translation);
}

}  // namespace tumble::geometry

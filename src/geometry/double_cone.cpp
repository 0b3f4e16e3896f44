// geometry/double_cone: the double cone's solid, volume and surface
// (double_cone.hpp).
#include "geometry/double_cone.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "geometry/exact_surfaces.hpp"

namespace tumble::geometry {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("geometry: double_cone." + what);
}

}  // namespace

void validate(const DoubleConeParams& p) {
  require(std::isfinite(p.radius) && p.radius > 0, "radius must be > 0");
  require(std::isfinite(p.band_height) && p.band_height >= 0, "band_height must be >= 0");
  require(std::isfinite(p.cone_height) && p.cone_height > 0, "cone_height must be > 0");
  require(std::isfinite(p.end_radius) && p.end_radius >= 0 && p.end_radius < p.radius,
          "end_radius must be in [0, radius): the cones narrow towards the ends");
}

std::vector<Eigen::Vector2d> double_cone_profile(const DoubleConeParams& p) {
  validate(p);
  const double b = 0.5 * p.band_height, top = b + p.cone_height;
  std::vector<Eigen::Vector2d> v{{0.0, -top}};
  if (p.end_radius > 0) v.emplace_back(p.end_radius, -top);
  v.emplace_back(p.radius, -b);
  if (b > 0) v.emplace_back(p.radius, b);
  if (p.end_radius > 0) v.emplace_back(p.end_radius, top);
  v.emplace_back(0.0, top);
  return v;
}

SolidPtr make_double_cone_walls(const DoubleConeParams& p) {
  return make_complement(make_revolved_polygon(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), double_cone_profile(p)));
}

double double_cone_volume_closed_form(const DoubleConeParams& p) {
  validate(p);
  const double r = p.radius, e = p.end_radius;
  return M_PI * r * r * p.band_height + 2.0 * M_PI * p.cone_height / 3.0 * (r * r + r * e + e * e);
}

BoundingBox double_cone_bounds(const DoubleConeParams& p) {
  const double top = 0.5 * p.band_height + p.cone_height;
  return {Eigen::Vector3d(-p.radius, -p.radius, -top), Eigen::Vector3d(p.radius, p.radius, top)};
}

SurfaceMesh double_cone_surface(const DoubleConeParams& p) {
  SurfaceMesh m;
  add_revolved_surface(m, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), double_cone_profile(p), 96);
  return m;
}

}  // namespace tumble::geometry

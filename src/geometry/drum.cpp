// geometry/drum: the rotating drum's solid, volume and surface (drum.hpp).
#include "geometry/drum.hpp"

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "geometry/exact_surfaces.hpp"

namespace tumble::geometry {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("geometry: drum." + what);
}

// Unit direction from the axis to lifter k, in the y-z plane, the first down.
Eigen::Vector3d lifter_direction(const DrumParams& p, int k) {
  const double t = 2.0 * M_PI * k / p.lifters;
  return {0.0, std::sin(t), -std::cos(t)};
}

}  // namespace

void validate(const DrumParams& p) {
  require(std::isfinite(p.radius) && p.radius > 0, "radius must be > 0");
  require(std::isfinite(p.length) && p.length > 0, "length must be > 0");
  require(p.lifters >= 0 && p.lifters <= 64, "lifters must be in [0, 64]");
  if (p.lifters == 0) return;
  require(std::isfinite(p.lifter_height) && p.lifter_height > 0 && p.lifter_height < p.radius,
          "lifter_height must be in (0, radius)");
  require(std::isfinite(p.lifter_width) && p.lifter_width > 0 && p.lifter_width < 2 * p.radius,
          "lifter_width must be in (0, 2 radius)");
  // The bar's inner face must lie inside the chord where its corners meet
  // the wall, or its section is not the strip under the arc.
  require(p.radius - p.lifter_height < std::sqrt(p.radius * p.radius - 0.25 * p.lifter_width * p.lifter_width),
          "lifter_height must exceed the sagitta of a bar's width, R - sqrt(R^2 - w^2/4)");
  // A bar lies in the sector of half angle atan(w / 2 (R - h)) about its
  // radius; neighbours must not share any of it.
  const double half_angle = std::atan(0.5 * p.lifter_width / (p.radius - p.lifter_height));
  require(p.lifters == 1 || half_angle < M_PI / p.lifters,
          "lifter_width: " + std::to_string(p.lifters) + " lifters this wide overlap each other");
}

double drum_shell_overhang(const DrumParams& p) { return p.ends == DrumEnds::fixed ? p.length : 0.0; }

SolidPtr make_drum_walls(const DrumParams& p) {
  validate(p);
  const double length = p.length + 2.0 * drum_shell_overhang(p);
  std::vector<SolidPtr> parts{make_complement(make_cylinder(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), p.radius, length))};
  for (int k = 0; k < p.lifters; ++k) {
    const Eigen::Vector3d d = lifter_direction(p, k);
    Eigen::Matrix3d axes;
    axes.col(0) = Eigen::Vector3d::UnitX();
    axes.col(1) = d;
    axes.col(2) = axes.col(0).cross(d);
    // Radially from R - h to R + h: the outer face lies beyond the wall, so
    // only the bar's inner faces and sides are surfaces of the walls.
    const Eigen::Vector3d half(0.5 * length + p.lifter_height, p.lifter_height, 0.5 * p.lifter_width);
    parts.push_back(make_box(p.radius * d, half, axes));
  }
  return parts.size() == 1 ? parts[0] : make_union(parts);
}

double drum_volume_closed_form(const DrumParams& p) {
  validate(p);
  const double r = p.radius, a = 0.5 * p.lifter_width;
  const double bar = p.lifters ? a * std::sqrt(r * r - a * a) + r * r * std::asin(a / r) - 2.0 * a * (r - p.lifter_height) : 0.0;
  return M_PI * r * r * p.length - p.lifters * p.length * bar;
}

BoundingBox drum_bounds(const DrumParams& p) {
  return {Eigen::Vector3d(-0.5 * p.length, -p.radius, -p.radius), Eigen::Vector3d(0.5 * p.length, p.radius, p.radius)};
}

std::vector<FacePlane> drum_end_plates(const DrumParams& p) {
  validate(p);
  if (p.ends != DrumEnds::fixed) return {};
  const double l = 0.5 * p.length;
  return {{Eigen::Vector3d(-l, 0, 0), Eigen::Vector3d::UnitX()}, {Eigen::Vector3d(l, 0, 0), -Eigen::Vector3d::UnitX()}};
}

namespace {

// The closed 96-sided prism (drum_surface's for turning caps), split into its wall (the tube) and its two
// caps: a cap's triangles have every corner on an end plane. Both share
// the rim's vertices, so together they are the closed prism again.
struct DrumShell {
  SurfaceMesh tube, caps;
};

DrumShell drum_shell(const DrumParams& p) {
  SurfaceMesh closed;
  const double r = p.radius, l = 0.5 * p.length;
  add_revolved_surface(closed, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(),
                       {{0.0, -l}, {r, -l}, {r, l}, {0.0, l}}, 96);
  DrumShell out;
  out.tube.vertices = out.caps.vertices = closed.vertices;
  for (const auto& t : closed.triangles) {
    const double x = closed.vertices[t[0]].x(), tol = 1e-12 * l;
    const bool cap = std::abs(std::abs(x) - l) <= tol && std::abs(closed.vertices[t[1]].x() - x) <= tol &&
                     std::abs(closed.vertices[t[2]].x() - x) <= tol;
    (cap ? out.caps : out.tube).triangles.push_back(t);
  }
  return out;
}

}  // namespace

SurfaceMesh drum_end_plates_surface(const DrumParams& p) {
  validate(p);
  if (p.ends != DrumEnds::fixed) return {};
  return drum_shell(p).caps;
}

SurfaceMesh drum_surface(const DrumParams& p) {
  validate(p);
  const double r = p.radius, l = 0.5 * p.length;
  SurfaceMesh m;
  if (p.ends == DrumEnds::turning)
    add_revolved_surface(m, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), {{0.0, -l}, {r, -l}, {r, l}, {0.0, l}}, 96);
  else
    m = drum_shell(p).tube;
  for (int k = 0; k < p.lifters; ++k) {
    const Eigen::Vector3d d = lifter_direction(p, k);
    const double inner = r - p.lifter_height, chord = std::sqrt(r * r - 0.25 * p.lifter_width * p.lifter_width);
    const Eigen::Vector3d axes[3] = {Eigen::Vector3d::UnitX(), d, Eigen::Vector3d::UnitX().cross(d)};
    const double half[3] = {l, 0.5 * (chord - inner), 0.5 * p.lifter_width};
    add_box(m, 0.5 * (inner + chord) * d, axes, half);
  }
  return m;
}

}  // namespace tumble::geometry

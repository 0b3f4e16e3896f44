// geometry/bohle_tote: the Bohle-type tote's solid, volume and surface
// (bohle_tote.hpp).
#include "geometry/bohle_tote.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "geometry/exact_surfaces.hpp"

namespace tumble::geometry {
namespace {

using V = Eigen::Vector3d;

void require(bool ok, const std::string& what) {
  if (!ok) throw InputError("geometry: bohle_tote." + what);
}

constexpr int kSegments = 96;  // divisible by 4: the ledge's corners take a quarter each

}  // namespace

void validate(const BohleToteParams& p) {
  require(std::isfinite(p.bin_width) && p.bin_width > 0, "bin_width must be > 0");
  require(std::isfinite(p.bin_height) && p.bin_height > 0, "bin_height must be > 0");
  require(std::isfinite(p.hopper_height) && p.hopper_height > 0, "hopper_height must be > 0");
  require(std::isfinite(p.hopper_diameter) && p.hopper_diameter > 0 && p.hopper_diameter <= p.bin_width,
          "hopper_diameter must be in (0, bin_width]: the cone starts inside the bin's floor");
  require(std::isfinite(p.outlet_diameter) && p.outlet_diameter >= 0 && p.outlet_diameter < p.hopper_diameter,
          "outlet_diameter must be in [0, hopper_diameter): the hopper narrows downwards");
}

SolidPtr make_bohle_tote_walls(const BohleToteParams& p) {
  validate(p);
  const double w = 0.5 * p.bin_width;
  const double far = 100.0 * std::max(p.bin_width, p.bin_height + p.hopper_height);  // stands in for infinity
  std::vector<SolidPtr> parts;
  // Beside each bin wall, above the junction: {+-x >= w, z >= 0} and the same in y.
  for (int axis = 0; axis < 2; ++axis)
    for (int side = -1; side <= 1; side += 2) {
      V centre(0, 0, far);
      centre[axis] = side * (w + far);
      parts.push_back(make_box(centre, V::Constant(far)));
    }
  parts.push_back(make_half_space(V(0, 0, p.bin_height), V(0, 0, -1)));  // over the lid
  // Below the junction, outside the cone: in (rho, z) the ledge from the
  // cone's top out to `far`, down, back along the axis to the outlet, the
  // outlet and the cone.
  const double top = 0.5 * p.hopper_diameter, out = 0.5 * p.outlet_diameter, h = p.hopper_height;
  std::vector<Eigen::Vector2d> profile{{top, 0.0}, {far, 0.0}, {far, -far}, {0.0, -far}, {0.0, -h}};
  if (out > 0) profile.emplace_back(out, -h);
  parts.push_back(make_revolved_polygon(V::Zero(), V::UnitZ(), profile));
  return make_union(parts);
}

double bohle_tote_volume_closed_form(const BohleToteParams& p) {
  validate(p);
  const double r1 = 0.5 * p.hopper_diameter, r2 = 0.5 * p.outlet_diameter;
  return p.bin_width * p.bin_width * p.bin_height + M_PI * p.hopper_height / 3.0 * (r1 * r1 + r1 * r2 + r2 * r2);
}

BoundingBox bohle_tote_bounds(const BohleToteParams& p) {
  const double w = 0.5 * p.bin_width;
  return {V(-w, -w, -p.hopper_height), V(w, w, p.bin_height)};
}

SurfaceMesh bohle_tote_surface(const BohleToteParams& p) {
  validate(p);
  SurfaceMesh m;
  const double w = 0.5 * p.bin_width, hb = p.bin_height, hh = p.hopper_height;
  const double top = 0.5 * p.hopper_diameter, out = 0.5 * p.outlet_diameter;
  const V corner[4] = {V(w, w, 0), V(-w, w, 0), V(-w, -w, 0), V(w, -w, 0)};  // quadrants 0..3, counter-clockwise
  for (int k = 0; k < 4; ++k) {
    const V a = corner[k], b = corner[(k + 1) % 4];
    add_polygon(m, {a, b, b + V(0, 0, hb), a + V(0, 0, hb)}, -(a + b));  // bin wall, normal inwards
  }
  add_polygon(m, {corner[0] + V(0, 0, hb), corner[1] + V(0, 0, hb), corner[2] + V(0, 0, hb), corner[3] + V(0, 0, hb)},
              V(0, 0, -1));
  const auto ring = [&](double r, double z, int k) {
    const double t = 2.0 * M_PI * k / kSegments;
    return V(r * std::cos(t), r * std::sin(t), z);
  };
  const double min_area = 1e-12 * p.bin_width * p.bin_width;
  const auto add_triangle = [&](const V& a, const V& b, const V& c, const V& normal) {
    if ((b - a).cross(c - a).norm() > min_area) add_polygon(m, {a, b, c}, normal);
  };
  // The ledge: each corner fans over its quarter of the cone's top, and the
  // triangle between two corners' fans along a wall (none when the cone
  // touches the wall there).
  for (int q = 0; q < 4; ++q) {
    for (int k = q * kSegments / 4; k < (q + 1) * kSegments / 4; ++k)
      add_triangle(corner[q], ring(top, 0, k), ring(top, 0, k + 1), V::UnitZ());
    add_triangle(corner[(q + 3) % 4], ring(top, 0, q * kSegments / 4), corner[q], V::UnitZ());
  }
  for (int k = 0; k < kSegments; ++k) {
    const V a = ring(top, 0, k), b = ring(top, 0, k + 1);
    const V inward = -(a + b) + V(0, 0, 2 * (top - out) / hh * 0.5 * (a + b).norm());
    if (out > 0) add_polygon(m, {a, b, ring(out, -hh, k + 1), ring(out, -hh, k)}, inward);
    else add_polygon(m, {a, b, V(0, 0, -hh)}, inward);
  }
  if (out > 0) {
    std::vector<V> outlet;
    for (int k = 0; k < kSegments; ++k) outlet.push_back(ring(out, -hh, k));
    add_polygon(m, outlet, V::UnitZ());
  }
  return m;
}

}  // namespace tumble::geometry

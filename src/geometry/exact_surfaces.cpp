#include "geometry/exact_surfaces.hpp"

#include <cmath>
#include <stdexcept>

namespace tumble::geometry {
using V = Eigen::Vector3d;

void add_polygon(SurfaceMesh& m, const std::vector<V>& poly, const V& outward) {
  const int base = static_cast<int>(m.vertices.size());
  for (const V& v : poly) m.vertices.push_back(v);
  const bool flip = (poly[1] - poly[0]).cross(poly[2] - poly[0]).dot(outward) < 0.0;
  for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
    const int a = base, b = base + static_cast<int>(k), c = base + static_cast<int>(k + 1);
    m.triangles.push_back(flip ? std::array<int, 3>{a, c, b} : std::array<int, 3>{a, b, c});
  }
}

void add_box(SurfaceMesh& m, const V& centre, const V axes[3], const double half[3]) {
  for (int a = 0; a < 3; ++a)
    for (int s = -1; s <= 1; s += 2) {
      const V n = s * axes[a];
      const V u = half[(a + 1) % 3] * axes[(a + 1) % 3], w = half[(a + 2) % 3] * axes[(a + 2) % 3];
      const V c = centre + half[a] * n;
      add_polygon(m, {c - u - w, c + u - w, c + u + w, c - u + w}, n);
    }
}

void add_revolved_surface(SurfaceMesh& m, const V& centre, const V& axis_in, const std::vector<Eigen::Vector2d>& profile,
                          int segments) {
  if (segments < 3) throw std::invalid_argument("add_revolved_surface: need at least 3 segments");
  const V axis = axis_in.normalized();
  const V e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  double twice_area = 0.0;
  for (std::size_t i = 0, j = profile.size() - 1; i < profile.size(); j = i++)
    twice_area += profile[j].x() * profile[i].y() - profile[i].x() * profile[j].y();
  const double turn = twice_area > 0 ? 1.0 : -1.0;  // inside on the left of each edge when counter-clockwise
  const auto point = [&](const Eigen::Vector2d& v, int k) {
    const double t = 2.0 * M_PI * k / segments;
    return V(centre + v.x() * (std::cos(t) * e1 + std::sin(t) * e2) + v.y() * axis);
  };
  for (std::size_t i = 0, j = profile.size() - 1; i < profile.size(); j = i++) {
    const Eigen::Vector2d& a = profile[j];
    const Eigen::Vector2d& b = profile[i];
    if (a.x() == 0.0 && b.x() == 0.0) continue;
    const Eigen::Vector2d e = b - a, in = turn * Eigen::Vector2d(-e.y(), e.x());
    for (int k = 0; k < segments; ++k) {
      const double t = 2.0 * M_PI * (k + 0.5) / segments;
      const V hint = in.x() * (std::cos(t) * e1 + std::sin(t) * e2) + in.y() * axis;
      std::vector<V> poly;
      if (a.x() > 0.0) poly.push_back(point(a, k)), poly.push_back(point(a, k + 1));
      else poly.push_back(point(a, 0));
      if (b.x() > 0.0) poly.push_back(point(b, k + 1)), poly.push_back(point(b, k));
      else poly.push_back(point(b, 0));
      add_polygon(m, poly, hint);
    }
  }
}

SurfaceMesh tote_surface(const ToteParams& p) {
  SurfaceMesh m;
  const CavityMesh c = tote_cavity_mesh(p);
  const auto planes = tote_face_planes(p);  // the same faces, with inward normals
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    std::vector<V> poly;
    for (int k : c.faces[f]) poly.push_back(c.vertices[k]);
    add_polygon(m, poly, planes[f].normal);
  }
  return m;
}

SurfaceMesh baffle_surface(const BaffleParams& p, int segments) {
  if (segments < 3) throw std::invalid_argument("baffle_surface: need at least 3 segments");
  validate(p);
  SurfaceMesh m;
  const V axis = p.shaft_axis.normalized();
  // Two directions across the shaft.
  const V ref = std::fabs(axis.z()) < 0.9 ? V(0, 0, 1) : V(1, 0, 0);
  const V e1 = (ref - ref.dot(axis) * axis).normalized(), e2 = axis.cross(e1);
  const double r = 0.5 * p.shaft_diameter, half = 0.5 * p.shaft_length;
  std::vector<V> ring;
  for (int k = 0; k < segments; ++k) {
    const double t = 2.0 * M_PI * k / segments;
    ring.push_back(r * (std::cos(t) * e1 + std::sin(t) * e2));
  }
  const V c0 = p.shaft_centre - half * axis, c1 = p.shaft_centre + half * axis;
  for (int k = 0; k < segments; ++k) {
    const V& a = ring[k];
    const V& b = ring[(k + 1) % segments];
    add_polygon(m, {c0 + a, c0 + b, c1 + b, c1 + a}, a + b);
  }
  std::vector<V> cap0, cap1;
  for (const V& q : ring) {
    cap0.push_back(c0 + q);
    cap1.push_back(c1 + q);
  }
  add_polygon(m, cap0, -axis);
  add_polygon(m, cap1, axis);
  const V blade_centre = p.shaft_centre + p.blade_offset * axis;
  for (const V& d : blade_directions(p)) {
    const V axes[3] = {axis, d, axis.cross(d)};
    const double halves[3] = {0.5 * p.blade_length, 0.5 * p.blade_width, 0.5 * p.blade_thickness};
    add_box(m, blade_centre + 0.5 * p.blade_width * d, axes, halves);
  }
  return m;
}

double enclosed_volume(const SurfaceMesh& m) {
  double six_v = 0.0;
  for (const auto& t : m.triangles)
    six_v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]]));
  return six_v / 6.0;
}

}  // namespace tumble::geometry

// analysis/section_outline: plane-mesh section and its drawing (see the header).
#include "analysis/section_outline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tumble::analysis {

std::vector<OutlineSegment> section_outline(const std::vector<Vec3>& vertices,
                                            const std::vector<std::array<int, 3>>& triangles, const Vec3& axis,
                                            const Vec3& centre, const SliceSpec& slice) {
  const PictureAxes ax = picture_axes(axis, slice);
  // Each vertex in picture coordinates: (u, v) and its height above the plane.
  std::vector<Vec3> q(vertices.size());
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Vec3 x{vertices[i][0] - centre[0], vertices[i][1] - centre[1], vertices[i][2] - centre[2]};
    q[i] = {dot(x, ax.right), dot(x, ax.upward), dot(x, ax.normal) - slice.offset};
  }
  std::vector<OutlineSegment> out;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    for (int c : tri)
      if (c < 0 || static_cast<std::size_t>(c) >= vertices.size())
        throw std::invalid_argument("section outline: triangle " + std::to_string(t) + " has corner " +
                                    std::to_string(c) + " of " + std::to_string(vertices.size()) + " vertices");
    // The crossing on each edge whose ends lie on opposite sides.
    double pts[2][2];
    int found = 0;
    for (int e = 0; e < 3 && found < 2; ++e) {
      const Vec3& a = q[tri[e]];
      const Vec3& b = q[tri[(e + 1) % 3]];
      const bool a_above = a[2] >= 0.0, b_above = b[2] >= 0.0;
      if (a_above == b_above) continue;
      const double s = a[2] / (a[2] - b[2]);
      pts[found][0] = a[0] + s * (b[0] - a[0]);
      pts[found][1] = a[1] + s * (b[1] - a[1]);
      ++found;
    }
    if (found == 2) out.push_back({pts[0][0], pts[0][1], pts[1][0], pts[1][1]});
  }
  return out;
}

void draw_outline(io::RgbImage& image, const std::vector<OutlineSegment>& segments, const SliceSpec& slice,
                  const std::uint8_t colour[3], double width_px) {
  const double mpp = slice.metres_per_pixel;
  const double u_min = -0.5 * image.width * mpp, v_max = 0.5 * image.height * mpp;
  const double r = 0.5 * std::max(width_px, 1.0);
  const auto dab = [&](double px, double py) {  // a disc of radius r pixels around (px, py)
    const int i0 = std::max(0, static_cast<int>(std::floor(px - r))), i1 = std::min(image.width - 1, static_cast<int>(std::floor(px + r)));
    const int j0 = std::max(0, static_cast<int>(std::floor(py - r))), j1 = std::min(image.height - 1, static_cast<int>(std::floor(py + r)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double di = i + 0.5 - px, dj = j + 0.5 - py;
        if (di * di + dj * dj <= r * r)
          std::copy(colour, colour + 3, image.rgb.begin() + (static_cast<std::size_t>(j) * image.width + i) * 3);
      }
  };
  for (const OutlineSegment& s : segments) {
    // Pixel coordinates (x right from the left edge, y down from the top).
    double x0 = (s.u0 - u_min) / mpp, y0 = (v_max - s.v0) / mpp;
    double x1 = (s.u1 - u_min) / mpp, y1 = (v_max - s.v1) / mpp;
    // Clipped to the picture and a margin (Liang-Barsky), so the dabs below
    // are bounded by the picture's size whatever the segment's length.
    const double margin = r + 1.0;
    double t0 = 0.0, t1 = 1.0;
    const double dx = x1 - x0, dy = y1 - y0;
    const double p[4] = {-dx, dx, -dy, dy};
    const double d[4] = {x0 + margin, image.width + margin - x0, y0 + margin, image.height + margin - y0};
    bool inside = true;
    for (int k = 0; k < 4 && inside; ++k) {
      if (p[k] == 0.0) {
        inside = d[k] >= 0.0;
      } else {
        const double t = d[k] / p[k];
        if (p[k] < 0.0) t0 = std::max(t0, t); else t1 = std::min(t1, t);
        inside = t0 <= t1;
      }
    }
    if (!inside) continue;
    x1 = x0 + t1 * dx; y1 = y0 + t1 * dy;
    x0 = x0 + t0 * dx; y0 = y0 + t0 * dy;
    const double length = std::hypot(x1 - x0, y1 - y0);
    // Dabs half a pixel apart: a continuous line of the stated width.
    const int steps = std::max(1, static_cast<int>(std::ceil(2.0 * length)));
    for (int k = 0; k <= steps; ++k) {
      const double f = static_cast<double>(k) / steps;
      dab(x0 + f * (x1 - x0), y0 + f * (y1 - y0));
    }
  }
}

}  // namespace tumble::analysis

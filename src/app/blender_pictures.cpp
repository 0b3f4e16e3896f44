// app/blender_pictures: picture times and framing (see the header).
#include "app/blender_pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/pattern_picture.hpp"

namespace tumble::app {

std::vector<double> picture_revolutions(const config::BlenderConfig& b) {
  if (b.pictures_at.empty()) return {0.0, 0.5 * b.revolutions, b.revolutions};
  std::vector<double> kept;
  for (double r : b.pictures_at)
    if (r <= b.revolutions * (1.0 + 1e-12)) kept.push_back(r);
  return kept;
}

double picture_extent(const geometry::ToteParams& tote) {
  return 1.25 * std::sqrt(2.0) * std::max(tote.bin_width, tote.bin_height + tote.hopper_height);
}

namespace {

// 600 px a side; particles of the mean diameter where radii are missing; a
// slab 1.5 diameters thick, so a slice shows about one layer of particles.
analysis::SliceSpec slice_spec(analysis::SliceKind kind, const config::BlenderConfig& b) {
  const double extent = picture_extent(b.tote);
  analysis::SliceSpec s;
  s.kind = kind;
  s.half_thickness = 0.75 * b.diameter;
  s.metres_per_pixel = extent / 600.0;
  s.view_width = extent;
  s.view_height = extent;
  s.default_radius = 0.5 * b.diameter;
  return s;
}

}  // namespace

void write_pictures(const std::vector<std::array<double, 3>>& body, const HostParticles& h,
                    const RotationSchedule& rotation, const config::BlenderConfig& b, double revolutions,
                    const std::string& dir) {
  const Vec3 a = rotation.axis, c = rotation.centre;
  const std::array<double, 3> axis{a.x, a.y, a.z}, centre{c.x, c.y, c.z};
  for (auto kind : {analysis::SliceKind::radial, analysis::SliceKind::axial}) {
    char name[160];
    std::snprintf(name, sizeof name, "%s/%s_rev%06.3f.png", dir.c_str(),
                  kind == analysis::SliceKind::radial ? "radial" : "axial", revolutions);
    analysis::write_cross_section_png(body, h.species, h.radius, axis, centre, slice_spec(kind, b), name);
  }
}

}  // namespace tumble::app

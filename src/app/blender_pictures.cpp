// app/blender_pictures: picture times, framing and labels (see the header).
#include "app/blender_pictures.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "analysis/pattern_figure.hpp"
#include "analysis/pattern_picture.hpp"
#include "analysis/section_outline.hpp"
#include "geometry/exact_surfaces.hpp"
#include "geometry/vessel.hpp"

namespace tumble::app {

std::vector<BodySurface> body_surfaces(const config::BlenderConfig& b) {
  std::vector<BodySurface> out{{"vessel", geometry::vessel_surface(b.vessel)}};
  geometry::SurfaceMesh plates = geometry::vessel_fixed_surface(b.vessel);
  if (!plates.triangles.empty()) out.push_back({"end plates", std::move(plates), false, true});
  if (b.baffle_enabled) out.push_back({"baffle", geometry::baffle_surface(b.baffle)});
  // A body's mesh encloses its material: the surface faces out of it, into
  // the free volume, as the vessel's does.
  for (const config::MeshBodyConfig& body : b.bodies) {
    geometry::SurfaceMesh m;
    m.vertices = body.mesh.mesh->vertices;
    const bool flip = body.mesh.report.signed_volume < 0;
    for (const auto& t : body.mesh.mesh->triangles) {
      const Eigen::Vector3d& a = m.vertices[t[0]];
      if ((m.vertices[t[1]] - a).cross(m.vertices[t[2]] - a).norm() == 0.0) continue;
      m.triangles.push_back(flip ? std::array<int, 3>{t[0], t[2], t[1]} : t);
    }
    out.push_back({body.name, std::move(m), body.rotating});
  }
  return out;
}

std::string surface_file_stem(const std::string& name) {
  std::string out = name;
  for (char& ch : out)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return out;
}

std::vector<double> picture_revolutions(const config::BlenderConfig& b) {
  if (b.pictures_at.empty()) return {0.0, 0.5 * b.revolutions, b.revolutions};
  std::vector<double> kept;
  for (double r : b.pictures_at)
    if (r <= b.revolutions * (1.0 + 1e-12)) kept.push_back(r);
  return kept;
}

double picture_extent(const config::BlenderConfig& b) { return geometry::picture_extent(b.vessel, b.axis_z()); }

namespace {

// The outline colours: the vessel mid grey, the baffle near black, both
// apart from the species colours and the white background.
constexpr std::uint8_t kVesselColour[3] = {110, 110, 110};
constexpr std::uint8_t kBaffleColour[3] = {20, 20, 20};

// 600 px a side; particles of the mean diameter where radii are missing; a
// slab 1.5 diameters thick, so a slice shows about one layer of particles.
analysis::SliceSpec slice_spec(analysis::SliceKind kind, const config::BlenderConfig& b) {
  const double extent = picture_extent(b);
  analysis::SliceSpec s;
  s.kind = kind;
  s.half_thickness = 0.75 * b.diameter;
  s.metres_per_pixel = extent / 600.0;
  s.view_width = extent;
  s.view_height = extent;
  s.default_radius = 0.5 * b.diameter;
  return s;
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// `text` in lines of at most about `width` characters, broken after ", "
// or at a space where it can be (a long case path and many --set values).
std::vector<std::string> wrapped(const std::string& text, std::size_t width) {
  std::vector<std::string> lines;
  std::string rest = text;
  while (rest.size() > width) {
    std::size_t cut = rest.rfind(", ", width);
    std::size_t skip = 2;
    if (cut == std::string::npos || cut < width / 3) {
      cut = rest.rfind(' ', width);
      skip = 1;
    }
    if (cut == std::string::npos || cut == 0) break;
    lines.push_back(rest.substr(0, cut + (skip == 2 ? 1 : 0)));
    rest = rest.substr(cut + skip);
  }
  lines.push_back(rest);
  return lines;
}

analysis::FigureText figure_text(analysis::SliceKind kind, const analysis::SliceSpec& s, double revolutions,
                                 const PictureLabels& labels) {
  const bool radial = kind == analysis::SliceKind::radial;
  analysis::FigureText t;
  t.title_lines = wrapped(labels.title, 90);
  t.title_lines.push_back(std::string(radial ? "radial" : "axial") + " pattern at revolution " +
                          format("%.3f", revolutions) + " (t = " + format("%.3f", labels.time) +
                          " s), in the vessel's frame");
  const std::string where = s.offset == 0.0 ? "through its centre point"
                                            : format("%.1f mm", s.offset * 1e3) + " from its centre point";
  t.title_lines.push_back(std::string(radial ? "section perpendicular to the rotation axis, "
                                             : "section through the rotation axis and the vessel's up, ") +
                          (radial ? where + ", " : "") + "beads within " + format("%.1f", s.half_thickness * 1e3) +
                          " mm of it");
  t.x_label = radial ? "across the axis (up x axis)" : "along the rotation axis";
  t.y_label = "vessel's up, perpendicular to the axis";
  t.keys.push_back({"species A", {analysis::kColourA[0], analysis::kColourA[1], analysis::kColourA[2]}, analysis::KeyMark::disc});
  t.keys.push_back({"species B", {analysis::kColourB[0], analysis::kColourB[1], analysis::kColourB[2]}, analysis::KeyMark::disc});
  for (const BodySurface& surface : labels.surfaces) {
    if (!surface.rotating && !surface.on_axis) continue;  // a fixed body moves in the vessel's frame: not drawn
    const std::uint8_t* c = surface.name == "vessel" || surface.on_axis ? kVesselColour : kBaffleColour;
    t.keys.push_back({surface.name + " (section)", {c[0], c[1], c[2]}, analysis::KeyMark::line});
  }
  return t;
}

}  // namespace

std::string write_pictures(const std::vector<std::array<double, 3>>& body, const HostParticles& h,
                           const RotationSchedule& rotation, const config::BlenderConfig& b, double revolutions,
                           const PictureLabels& labels, const std::string& dir) {
  const Vec3 a = rotation.axis, c = rotation.centre;
  const std::array<double, 3> axis{a.x, a.y, a.z}, centre{c.x, c.y, c.z};
  // The surfaces' vertices as the analysis takes them, once for both pictures.
  std::vector<std::vector<analysis::Vec3>> vertices(labels.surfaces.size());
  for (std::size_t k = 0; k < labels.surfaces.size(); ++k)
    for (const auto& v : labels.surfaces[k].mesh.vertices) vertices[k].push_back({v.x(), v.y(), v.z()});
  std::string problem;
  for (auto kind : {analysis::SliceKind::radial, analysis::SliceKind::axial}) {
    char name[160];
    std::snprintf(name, sizeof name, "%s/%s_rev%06.3f.png", dir.c_str(),
                  kind == analysis::SliceKind::radial ? "radial" : "axial", revolutions);
    const analysis::SliceSpec slice = slice_spec(kind, b);
    io::RgbImage image = analysis::render_cross_section(body, h.species, h.radius, axis, centre, slice);
    for (std::size_t k = 0; k < labels.surfaces.size(); ++k) {
      const BodySurface& surface = labels.surfaces[k];
      if (!surface.rotating && !surface.on_axis) continue;
      const auto segments = analysis::section_outline(vertices[k], surface.mesh.triangles, axis, centre, slice);
      analysis::draw_outline(image, segments, slice,
                             surface.name == "vessel" || surface.on_axis ? kVesselColour : kBaffleColour, 2.5);
    }
    std::string why;
    if (!analysis::write_pattern_figure(image, analysis::centred_frame(image, slice), figure_text(kind, slice, revolutions, labels), name, &why) &&
        problem.empty())
      problem = why;
  }
  return problem;
}

}  // namespace tumble::app

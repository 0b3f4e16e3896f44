#include "analysis/pattern_picture.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tumble::analysis {
namespace {

constexpr double kMaxPixels = 16384.0;

int pixels(double extent, double metres_per_pixel, const char* what) {
  if (!std::isfinite(extent) || !(extent > 0.0))
    throw std::invalid_argument(std::string("picture ") + what + " must be positive");
  // Compared before dividing so that a tiny scale cannot overflow.
  if (extent / kMaxPixels > metres_per_pixel)
    throw std::invalid_argument(std::string("picture ") + what + " exceeds 16384 pixels at this scale");
  return std::max(1, static_cast<int>(std::lround(extent / metres_per_pixel)));
}

}  // namespace

PictureAxes picture_axes(const Vec3& axis_in, const SliceSpec& slice) {
  const Vec3 axis = normalised(axis_in, "rotation axis");
  const Vec3 up = normalised(slice.up, "picture 'up' direction");
  const double a = dot(up, axis);
  const Vec3 perp{up[0] - a * axis[0], up[1] - a * axis[1], up[2] - a * axis[2]};
  if (!(std::sqrt(dot(perp, perp)) > 1e-6))
    throw std::invalid_argument("picture 'up' direction is parallel to the rotation axis");
  const Vec3 upward = normalised(perp, "picture 'up' direction");
  if (slice.kind == SliceKind::radial) return {cross(upward, axis), upward, axis};
  return {axis, upward, cross(axis, upward)};
}

std::pair<int, int> picture_size(const SliceSpec& slice) {
  if (!std::isfinite(slice.metres_per_pixel) || !(slice.metres_per_pixel > 0.0))
    throw std::invalid_argument("picture metres_per_pixel must be positive");
  return {pixels(slice.view_width, slice.metres_per_pixel, "view_width"),
          pixels(slice.view_height, slice.metres_per_pixel, "view_height")};
}

io::RgbImage render_cross_section(const Positions& positions, const std::vector<int>& species,
                                  const std::vector<double>& radius, const Vec3& axis, const Vec3& centre,
                                  const SliceSpec& slice) {
  if (positions.size() != species.size())
    throw std::invalid_argument("picture: " + std::to_string(positions.size()) + " positions but " +
                                std::to_string(species.size()) + " species");
  if (!radius.empty() && radius.size() != positions.size())
    throw std::invalid_argument("picture: " + std::to_string(positions.size()) + " positions but " +
                                std::to_string(radius.size()) + " radii");
  if (!std::isfinite(slice.half_thickness) || slice.half_thickness < 0.0)
    throw std::invalid_argument("picture half_thickness must be >= 0");
  if (!std::isfinite(slice.offset)) throw std::invalid_argument("picture offset is not finite");
  if (radius.empty() && !(std::isfinite(slice.default_radius) && slice.default_radius > 0.0))
    throw std::invalid_argument("picture: no radii given and default_radius is not positive");
  const auto [width, height] = picture_size(slice);
  const PictureAxes ax = picture_axes(make_axis_frame(axis, centre).axis, slice);
  const double mpp = slice.metres_per_pixel;
  const double u_min = -0.5 * width * mpp;
  const double v_max = 0.5 * height * mpp;

  struct Disc {
    double depth, u, v, r;
    int species;
  };
  std::vector<Disc> discs;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    if (species[i] != 0 && species[i] != 1)
      throw std::invalid_argument("picture: particle " + std::to_string(i) + " has species " +
                                  std::to_string(species[i]) + " (must be 0 = A or 1 = B)");
    const double r = radius.empty() ? slice.default_radius : radius[i];
    if (!std::isfinite(r) || !(r > 0.0))
      throw std::invalid_argument("picture: particle " + std::to_string(i) + " has radius " + std::to_string(r));
    for (double c : positions[i])
      if (!std::isfinite(c))
        throw std::invalid_argument("picture: particle " + std::to_string(i) + " has a non-finite position");
    const Vec3 x{positions[i][0] - centre[0], positions[i][1] - centre[1], positions[i][2] - centre[2]};
    const double depth = dot(x, ax.normal) - slice.offset;
    const double beyond = std::fabs(depth) - slice.half_thickness;
    if (beyond >= r) continue;
    const double rc = beyond <= 0.0 ? r : std::sqrt(r * r - beyond * beyond);
    const double u = dot(x, ax.right), v = dot(x, ax.upward);
    if (u + rc < u_min || u - rc > -u_min || v + rc < -v_max || v - rc > v_max) continue;
    discs.push_back({depth, u, v, rc, species[i]});
  }
  // The viewer looks along -normal: larger depth is nearer, drawn later.
  std::stable_sort(discs.begin(), discs.end(), [](const Disc& a, const Disc& b) { return a.depth < b.depth; });

  io::RgbImage image;
  image.width = width;
  image.height = height;
  image.rgb.resize(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t p = 0; p < image.rgb.size(); p += 3)
    std::copy(kBackground, kBackground + 3, image.rgb.begin() + p);
  for (const Disc& d : discs) {
    // Every disc overlaps the view, so these bounds are within a few pixels of it.
    const int i0 = std::max(0, static_cast<int>(std::floor((d.u - d.r - u_min) / mpp)));
    const int i1 = std::min(width - 1, static_cast<int>(std::floor((d.u + d.r - u_min) / mpp)));
    const int j0 = std::max(0, static_cast<int>(std::floor((v_max - d.v - d.r) / mpp)));
    const int j1 = std::min(height - 1, static_cast<int>(std::floor((v_max - d.v + d.r) / mpp)));
    const std::uint8_t* colour = d.species == 0 ? kColourA : kColourB;
    for (int j = j0; j <= j1; ++j) {
      const double dv = v_max - (j + 0.5) * mpp - d.v;
      for (int i = i0; i <= i1; ++i) {
        const double du = u_min + (i + 0.5) * mpp - d.u;
        if (du * du + dv * dv > d.r * d.r) continue;
        std::copy(colour, colour + 3, image.rgb.begin() + (static_cast<std::size_t>(j) * width + i) * 3);
      }
    }
  }
  return image;
}

void write_cross_section_png(const Positions& positions, const std::vector<int>& species,
                             const std::vector<double>& radius, const Vec3& axis, const Vec3& centre,
                             const SliceSpec& slice, const std::string& path) {
  io::write_png(path, render_cross_section(positions, species, radius, axis, centre, slice));
}

}  // namespace tumble::analysis

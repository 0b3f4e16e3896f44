// analysis/pattern_picture: pictures of the mixing pattern, body frame: the
// particles cut by a slab through the axis centre, drawn as filled discs
// coloured by species (A blue, B orange, white background) at a fixed scale,
// so pictures of one run can be compared frame by frame.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "analysis/axis_frame.hpp"
#include "analysis/mixing_indices.hpp"
#include "io/png_file.hpp"

namespace tumble::analysis {

enum class SliceKind {
  radial,  // plane perpendicular to the axis: the radial pattern
  axial,   // plane containing the axis and `up`: the axial pattern
};

// Image axes (right, upward, towards the viewer = plane normal), right-handed:
//   radial: upward = `up` made perpendicular to the axis, normal = axis,
//           right = upward x axis;
//   axial:  right = axis, upward = `up` made perpendicular to the axis,
//           normal = right x upward.
// The plane passes through centre + offset * normal; the picture is centred
// on that point.
struct SliceSpec {
  SliceKind kind = SliceKind::radial;
  Vec3 up{0.0, 0.0, 1.0};        // body frame; must not be parallel to the axis
  double offset = 0.0;           // m, along the normal
  double half_thickness = 0.0;   // m, >= 0
  double metres_per_pixel = 0.0; // > 0
  double view_width = 0.0;       // m, picture width  = lround(view_width / metres_per_pixel) px
  double view_height = 0.0;      // m, picture height = lround(view_height / metres_per_pixel) px
  double default_radius = 0.0;   // m, disc radius when no radii are given
};

// The picture's axes in the body frame (as described above): right, upward
// and normal, unit vectors; throws std::invalid_argument for a bad `up`.
struct PictureAxes {
  Vec3 right, upward, normal;
};
PictureAxes picture_axes(const Vec3& axis, const SliceSpec& slice);

// Pixel size of the picture; throws std::invalid_argument for a bad spec
// (sizes <= 0, more than 16384 px a side).
std::pair<int, int> picture_size(const SliceSpec& slice);

// A particle whose centre lies within the slab (|distance| <= half_thickness)
// is drawn with its full radius; one that only reaches into it with the radius
// of its section by the nearer slab face, sqrt(R^2 - (|distance| - h)^2).
// Particles nearer the viewer are drawn last. `radius` may be empty.
// Throws std::invalid_argument for mismatched sizes, species not 0/1, a
// radius <= 0 or non-finite input; std::runtime_error if the file cannot be
// written (nothing is left at `path` then).
io::RgbImage render_cross_section(const Positions& positions, const std::vector<int>& species,
                                  const std::vector<double>& radius, const Vec3& axis, const Vec3& centre,
                                  const SliceSpec& slice);
void write_cross_section_png(const Positions& positions, const std::vector<int>& species,
                             const std::vector<double>& radius, const Vec3& axis, const Vec3& centre,
                             const SliceSpec& slice, const std::string& path);

// The species colours, RGB (Tableau 10 blue and orange: distinct for the
// common colour-vision deficiencies).
constexpr std::uint8_t kColourA[3] = {31, 119, 180};
constexpr std::uint8_t kColourB[3] = {255, 127, 14};
constexpr std::uint8_t kBackground[3] = {255, 255, 255};

}  // namespace tumble::analysis

// analysis/section_outline: the vessel and baffle outline in a pattern
// picture: where the picture's plane (the slab's mid-plane) cuts a triangle
// mesh, as line segments in picture coordinates, and those segments drawn
// into the picture. The meshes are the exact surfaces of the body
// (geometry/exact_surfaces), in the body frame like the picture.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "analysis/pattern_picture.hpp"

namespace tumble::analysis {

// One piece of the outline: from (u0, v0) to (u1, v1), metres along the
// picture's right and upward axes from its centre point (centre + offset *
// normal, as in render_cross_section).
struct OutlineSegment {
  double u0, v0, u1, v1;
};

// The segments where the plane through centre + slice.offset * normal
// crosses each triangle. A vertex exactly on the plane counts as on its
// positive side, so a triangle touching the plane at one vertex gives no
// segment and a shared edge is not drawn twice. Throws
// std::invalid_argument for a triangle corner out of range.
std::vector<OutlineSegment> section_outline(const std::vector<Vec3>& vertices,
                                            const std::vector<std::array<int, 3>>& triangles, const Vec3& axis,
                                            const Vec3& centre, const SliceSpec& slice);

// Draws the segments into `image` (made by render_cross_section with the
// same slice) in `colour`, `width_px` pixels wide; parts outside the
// picture are clipped.
void draw_outline(io::RgbImage& image, const std::vector<OutlineSegment>& segments, const SliceSpec& slice,
                  const std::uint8_t colour[3], double width_px);

}  // namespace tumble::analysis

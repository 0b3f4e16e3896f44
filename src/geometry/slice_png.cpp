// PNG slices of an SdfGrid (see surface_export.hpp), written through the
// one PNG writer of tumble, io/png_file.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/error.hpp"
#include "geometry/surface_export.hpp"
#include "io/png_file.hpp"

namespace tumble::geometry {

SlicePicture render_slice(const SdfGrid& g, int axis, double position, int pixels_per_cell, const std::string& path) {
  if (axis < 0 || axis > 2) throw InputError("geometry: slice axis must be 0, 1 or 2 (x, y, z) for " + path);
  if (pixels_per_cell < 1 || pixels_per_cell > 64)
    throw InputError("geometry: pixels_per_cell must be 1..64 for " + path);
  const GridShape& s = g.shape;
  const double lo = s.origin[axis], hi = s.origin[axis] + s.spacing * (s.n[axis] - 1);
  if (!(position >= lo && position <= hi))
    throw InputError("geometry: slice plane " + std::to_string(position) + " m lies outside the grid (" +
                     std::to_string(lo) + " .. " + std::to_string(hi) + " m) for " + path);
  // In-plane axes (u to the right, v up), z up whenever z is in the plane.
  const int u = axis == 0 ? 1 : 0, v = axis == 2 ? 1 : 2;
  const int width = pixels_per_cell * (s.n[u] - 1), height = pixels_per_cell * (s.n[v] - 1);
  const double step = s.spacing / pixels_per_cell;

  std::vector<double> phi(static_cast<std::size_t>(width) * height);
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      Eigen::Vector3d p;
      p[axis] = position;
      p[u] = s.origin[u] + (c + 0.5) * step;
      p[v] = s.origin[v] + (height - r - 0.5) * step;  // row 0 is the top
      phi[static_cast<std::size_t>(r) * width + c] = sample(g, p).phi;
    }
  SlicePicture out;
  out.u_axis = u;
  out.v_axis = v;
  out.u_min = s.origin[u];
  out.v_min = s.origin[v];
  out.step = step;
  io::RgbImage& image = out.image;
  image.width = width;
  image.height = height;
  image.rgb.resize(3 * phi.size());
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const std::size_t at = static_cast<std::size_t>(r) * width + c;
      const bool free = phi[at] > 0.0;
      // The contour: a pixel whose right or lower neighbour is on the other side.
      const bool edge = (c + 1 < width && (phi[at + 1] > 0.0) != free) ||
                        (r + 1 < height && (phi[at + width] > 0.0) != free);
      const std::uint8_t* colour = edge ? kSliceContour : free ? kSliceFree : kSliceSolid;
      std::copy(colour, colour + 3, image.rgb.begin() + 3 * at);
    }
  return out;
}

void write_slice_png(const SdfGrid& g, int axis, double position, const std::string& path,
                     int pixels_per_cell) {
  io::write_png(path, render_slice(g, axis, position, pixels_per_cell, path).image);
}

}  // namespace tumble::geometry

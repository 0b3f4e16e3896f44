// PNG slices of an SdfGrid (see surface_export.hpp).
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <stdexcept>

#include "core/error.hpp"
#include "geometry/surface_export.hpp"
#include "io/atomic_file.hpp"

namespace tumble::geometry {
namespace {

// libpng reports errors by longjmp; only trivially destructible locals live
// between setjmp and the calls that may jump. Returns false on failure.
bool write_rgb_png(std::FILE* f, int width, int height, png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void write_slice_png(const SdfGrid& g, int axis, double position, const std::string& path,
                     int pixels_per_cell) {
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
  std::vector<png_byte> rgb(3 * phi.size());
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const std::size_t at = static_cast<std::size_t>(r) * width + c;
      const bool free = phi[at] > 0.0;
      // The contour: a pixel whose right or lower neighbour is on the other side.
      const bool edge = (c + 1 < width && (phi[at + 1] > 0.0) != free) ||
                        (r + 1 < height && (phi[at + width] > 0.0) != free);
      const png_byte colour[3] = {png_byte(edge ? 220 : free ? 255 : 64),
                                  png_byte(edge ? 30 : free ? 255 : 64),
                                  png_byte(edge ? 30 : free ? 255 : 64)};
      for (int ch = 0; ch < 3; ++ch) rgb[3 * at + ch] = colour[ch];
    }
  std::vector<png_bytep> rows(height);
  for (int r = 0; r < height; ++r) rows[r] = rgb.data() + 3 * static_cast<std::size_t>(r) * width;

  io::write_via_temporary(path, [&](const std::string& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw std::runtime_error("cannot write " + tmp);
    const bool ok = write_rgb_png(f, width, height, rows.data());
    const bool closed = std::fclose(f) == 0;
    if (!ok || !closed) throw std::runtime_error("libpng could not write " + tmp);
  });
}

}  // namespace tumble::geometry

// The zero surface and the slice pictures.
#include <png.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "geometry/surface_export.hpp"
#include "geometry_fixtures.hpp"

using namespace tumble::geometry;
using namespace tumble::geometry::testing;

namespace {

// Wall area of the cavity: lid W^2, outlet a^2, bin walls 4 W H_bin, hopper
// walls 4 (W + a)/2 * slant, slant = sqrt(H_hop^2 + ((W - a)/2)^2).
double tote_area(const ToteParams& t) {
  const double w = t.bin_width, a = t.outlet_width;
  const double slant = std::hypot(t.hopper_height, 0.5 * (w - a));
  return w * w + a * a + 4 * w * t.bin_height + 2 * (w + a) * slant;
}

// Total edge length: 4 bin edges, 4 lid and 4 junction edges of length W,
// 4 hopper corner edges sqrt(H_hop^2 + 2 ((W - a)/2)^2), 4 outlet edges a.
double tote_edge_length(const ToteParams& t) {
  const double w = t.bin_width, a = t.outlet_width;
  return 4 * t.bin_height + 8 * w + 4 * std::sqrt(t.hopper_height * t.hopper_height + 0.5 * (w - a) * (w - a)) +
         4 * a;
}

}  // namespace

TEST_CASE("tote zero surface has the cavity's area and is written as VTK", "[geometry]") {
  const ToteParams t;
  const double h = 2e-3;
  const SdfGrid g = voxelise(*make_tote_walls(t), tote_bounds(t), h, 3 * h);
  const SurfaceMesh m = extract_zero_surface(g);
  // Flat walls are exact (phi is linear along tetrahedron edges); at an edge
  // the surface cuts the corner within one cell, which changes the area by
  // less than h per unit length of edge.
  const double area = surface_area(m), exact = tote_area(t);
  std::printf("[geometry] tote 2 mm zero surface: %zu triangles, area %.5f m^2, exact %.5f m^2\n",
              m.triangles.size(), area, exact);
  CHECK(std::abs(area - exact) < h * tote_edge_length(t));

  const std::string path = scratch_dir("surface") + "/tote.vtk";
  write_surface_vtk(m, path);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  CHECK(line == "# vtk DataFile Version 3.0");
  std::size_t points = 0, polygons = 0;
  for (std::string word; in >> word;) {
    if (word == "POINTS") in >> points;
    if (word == "POLYGONS") in >> polygons;
  }
  CHECK(points == m.vertices.size());
  CHECK(polygons == m.triangles.size());
}

TEST_CASE("slice picture shows free space white and the walls grey", "[geometry]") {
  const ToteParams t;
  const double h = 5e-3;
  const SdfGrid g = voxelise(*make_tote_walls(t), tote_bounds(t), h, 2 * h);
  const std::string path = scratch_dir("slice") + "/tote-y0.png";
  const int ppc = 2;
  write_slice_png(g, 1, 0.0, path, ppc);

  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&image, path.c_str()) != 0);
  image.format = PNG_FORMAT_RGB;
  // Axis 1: x to the right, z up; width and height from the node counts.
  CHECK(image.width == static_cast<png_uint_32>(ppc * (g.shape.n[0] - 1)));
  CHECK(image.height == static_cast<png_uint_32>(ppc * (g.shape.n[2] - 1)));
  std::vector<png_byte> rgb(PNG_IMAGE_SIZE(image));
  REQUIRE(png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr) != 0);
  const auto pixel = [&](double x, double z) {
    const int c = static_cast<int>((x - g.shape.origin[0]) / h * ppc);
    const int r = static_cast<int>(image.height) - 1 - static_cast<int>((z - g.shape.origin[2]) / h * ppc);
    return rgb[3 * (static_cast<std::size_t>(r) * image.width + c)];
  };
  CHECK(pixel(0.0, 0.05) == 255);                 // inside the bin
  CHECK(pixel(0.12, -0.14) == 64);                // beside the outlet, in the wall
  CHECK_THROWS_AS(write_slice_png(g, 1, 1.0, path, ppc), tumble::InputError);
  CHECK_THROWS_AS(write_slice_png(g, 3, 0.0, path, ppc), tumble::InputError);
}

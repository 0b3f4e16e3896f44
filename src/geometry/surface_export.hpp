// geometry/surface_export: pictures of a grid for checking a geometry by eye:
// the phi = 0 surface for ParaView and PNG slices.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/sdf_grid.hpp"
#include "io/png_file.hpp"

namespace tumble::geometry {

struct SurfaceMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from phi > 0
};

// The phi = 0 surface by marching tetrahedra: each cell split into the six
// tetrahedra around its 0-7 diagonal (Kuhn's triangulation, conforming
// between cells, so the surface is closed where it does not leave the grid),
// linear interpolation of phi along tetrahedron edges (exact for flat walls).
// Vertices are shared between triangles through their grid edge.
SurfaceMesh extract_zero_surface(const SdfGrid& g);

double surface_area(const SurfaceMesh& m);

// VTK legacy ASCII PolyData (opens in ParaView), written atomically.
void write_surface_vtk(const SurfaceMesh& m, const std::string& path);
void write_zero_surface_vtk(const SdfGrid& g, const std::string& path);

// PNG of the grid's plane axis = position (axis 0: x, image y right z up;
// axis 1: y, image x right z up; axis 2: z, image x right y up): material
// (phi < 0) dark grey, free space white, the zero contour red. Sampled with
// sample_grid at pixel centres, pixels_per_cell (1..64) pixels per cell.
// Throws InputError for a bad axis, pixel count or a plane outside the grid.
void write_slice_png(const SdfGrid& g, int axis, double position, const std::string& path,
                     int pixels_per_cell);

// The same picture, not written, with where it lies: the in-plane axes
// (u to the right, v up: 0, 1, 2 for x, y, z), the lower left corner of
// its lower left pixel (m) and the pixel size (m). `what` names the slice in
// errors.
struct SlicePicture {
  io::RgbImage image;
  int u_axis = 0, v_axis = 0;
  double u_min = 0, v_min = 0, step = 0;
};
SlicePicture render_slice(const SdfGrid& g, int axis, double position, int pixels_per_cell, const std::string& what);

// The slice's colours, for a legend: solid, free space, zero contour.
constexpr std::uint8_t kSliceSolid[3] = {64, 64, 64};
constexpr std::uint8_t kSliceFree[3] = {255, 255, 255};
constexpr std::uint8_t kSliceContour[3] = {220, 30, 30};

}  // namespace tumble::geometry

// geometry/stl_export: a triangle mesh as binary STL, the format every CAD
// tool, mesher and DEM code reads (ParaView too), for the exact vessel and
// baffle surfaces (geometry/exact_surfaces): small, clean meshes a user can
// check in CAD or hand to another tool.
#pragma once
#include <cstdint>
#include <string>

#include "geometry/surface_export.hpp"

namespace tumble::geometry {

// Binary STL (80-byte header, uint32 triangle count, per triangle the unit
// normal and three corners as float32 and a zero uint16), little-endian,
// written atomically. The normal follows the corner order (right-hand
// rule), as the mesh gives it. Units: metres, as the mesh. Throws
// std::runtime_error naming the path if it cannot be written, or for a
// triangle corner out of range or a zero-area triangle. Returns the bytes
// written (84 + 50 per triangle).
std::uint64_t write_binary_stl(const SurfaceMesh& m, const std::string& header_text, const std::string& path);

}  // namespace tumble::geometry

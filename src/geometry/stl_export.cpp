// geometry/stl_export: binary STL writer (see the header).
#include "geometry/stl_export.hpp"

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "io/atomic_file.hpp"

namespace tumble::geometry {
namespace {

static_assert(sizeof(float) == 4, "STL stores float32");

void put_u32(std::vector<unsigned char>& b, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) b.push_back(static_cast<unsigned char>(v >> (8 * k)));
}

void put_f32(std::vector<unsigned char>& b, double v) {
  const float f = static_cast<float>(v);
  std::uint32_t bits;
  std::memcpy(&bits, &f, 4);
  put_u32(b, bits);  // little-endian whatever the host's byte order
}

}  // namespace

std::uint64_t write_binary_stl(const SurfaceMesh& m, const std::string& header_text, const std::string& path) {
  if (m.triangles.size() > 0xffffffffu) throw std::runtime_error(path + ": too many triangles for STL");
  std::vector<unsigned char> bytes(80, 0);
  // The header must not begin with "solid", or readers take the file for ASCII STL.
  const std::string header = "tumble binary STL: " + header_text;
  std::memcpy(bytes.data(), header.data(), std::min<std::size_t>(header.size(), 80));
  put_u32(bytes, static_cast<std::uint32_t>(m.triangles.size()));
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    for (int c : tri)
      if (c < 0 || static_cast<std::size_t>(c) >= m.vertices.size())
        throw std::runtime_error(path + ": triangle " + std::to_string(t) + " has corner " + std::to_string(c) +
                                 " of " + std::to_string(m.vertices.size()));
    const Eigen::Vector3d n = (m.vertices[tri[1]] - m.vertices[tri[0]]).cross(m.vertices[tri[2]] - m.vertices[tri[0]]);
    if (!(n.norm() > 0.0)) throw std::runtime_error(path + ": triangle " + std::to_string(t) + " has zero area");
    const Eigen::Vector3d unit = n.normalized();
    for (int k = 0; k < 3; ++k) put_f32(bytes, unit[k]);
    for (int c : tri)
      for (int k = 0; k < 3; ++k) put_f32(bytes, m.vertices[c][k]);
    bytes.push_back(0);
    bytes.push_back(0);
  }
  io::write_via_temporary(path, [&](const std::string& tmp) {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw std::runtime_error("cannot write " + tmp);
    const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    if (std::fclose(f) != 0 || !ok) throw std::runtime_error("write to " + tmp + " failed");
  });
  return bytes.size();
}

}  // namespace tumble::geometry

// io/png_file: the one PNG writer (and reader) of tumble: 8-bit RGB images
// through libpng's simplified API (libpng >= 1.6), which reports errors in a
// return value instead of longjmp, so no C++ object is skipped over by an
// error. Analysis pattern pictures and geometry slices both write through it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace tumble::io {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // row-major from the top row, 3 bytes a pixel
};

// Atomic (io::write_via_temporary). Throws std::runtime_error naming the path
// on failure, std::invalid_argument for a size that does not match.
void write_png(const std::string& path, const RgbImage& image);
// Throws std::runtime_error naming the path if it cannot be read.
RgbImage read_png(const std::string& path);

}  // namespace tumble::io

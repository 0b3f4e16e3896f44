#include "io/png_file.hpp"

#include <png.h>

#include <cstring>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace tumble::io {

void write_png(const std::string& path, const RgbImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw std::invalid_argument("PNG " + path + ": pixel buffer does not match " +
                                std::to_string(image.width) + " x " + std::to_string(image.height));
  write_via_temporary(path, [&](const std::string& tmp) {
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(image.width);
    png.height = static_cast<png_uint_32>(image.height);
    png.format = PNG_FORMAT_RGB;
    if (!png_image_write_to_file(&png, tmp.c_str(), 0, image.rgb.data(), 0, nullptr)) {
      const std::string why = png.message;
      png_image_free(&png);
      throw std::runtime_error("cannot write PNG " + tmp + ": " + why);
    }
  });
}

RgbImage read_png(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw std::runtime_error("cannot read PNG " + path + ": " + png.message);
  png.format = PNG_FORMAT_RGB;
  RgbImage image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error("cannot read PNG " + path + ": " + why);
  }
  return image;
}

}  // namespace tumble::io

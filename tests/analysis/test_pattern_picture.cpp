// Cross-section pictures: size from the scale, discs where the geometry puts
// them, colours by species; read back through libpng.
#include "tumble/source_paths.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "analysis/pattern_picture.hpp"
#include "io/png_file.hpp"

using namespace tumble::analysis;
using tumble::io::read_png;
using tumble::io::RgbImage;

namespace {

std::string tmp_path(const std::string& name) {
  std::filesystem::create_directories(TUMBLE_TEST_TMP);
  return std::string(TUMBLE_TEST_TMP) + "/" + name;
}

bool pixel_is(const RgbImage& img, int i, int j, const std::uint8_t* colour) {
  const std::size_t o = (static_cast<std::size_t>(j) * img.width + i) * 3;
  return img.rgb[o] == colour[0] && img.rgb[o + 1] == colour[1] && img.rgb[o + 2] == colour[2];
}

// 1 mm per pixel over 0.2 m x 0.1 m: 200 x 100 px; the plane's centre is at
// pixel (100, 50) (pixel centres at (i + 1/2) mm from the left edge).
SliceSpec spec(SliceKind kind) {
  SliceSpec s;
  s.kind = kind;
  s.up = {0, 0, 1};
  s.half_thickness = 0.005;
  s.metres_per_pixel = 0.001;
  s.view_width = 0.2;
  s.view_height = 0.1;
  return s;
}

}  // namespace

TEST_CASE("radial cross-section PNG has the scale's size and discs in place", "[analysis]") {
  // Axis x through c = (0.1, 0.2, 0.3), up z: right = up x axis = +y.
  // A at c (R = 10 mm); B at c + 50 mm y, 30 mm above; a third particle at
  // 12 mm from the plane only reaches the slab (h = 5 mm): drawn with radius
  // sqrt(10^2 - 7^2) = 7.14 mm; a fourth at 20 mm is not drawn.
  const Vec3 c{0.1, 0.2, 0.3};
  const Positions pos{{0.1, 0.2, 0.3}, {0.1, 0.25, 0.33}, {0.112, 0.15, 0.3}, {0.12, 0.2, 0.27}};
  const std::vector<int> species{0, 1, 1, 0};
  const std::vector<double> radius(4, 0.01);
  const std::string path = tmp_path("radial.png");
  write_cross_section_png(pos, species, radius, {1, 0, 0}, c, spec(SliceKind::radial), path);

  const RgbImage img = read_png(path);
  REQUIRE(img.width == 200);
  REQUIRE(img.height == 100);
  CHECK(pixel_is(img, 100, 50, kColourA));
  CHECK(pixel_is(img, 100 + 50, 50 - 30, kColourB));
  CHECK(pixel_is(img, 100 + 50 + 9, 50 - 30, kColourB));
  CHECK(pixel_is(img, 100 + 50 + 11, 50 - 30, kBackground));
  CHECK(pixel_is(img, 100 - 50 + 6, 50, kColourB));
  CHECK(pixel_is(img, 100 - 50 + 8, 50, kBackground));
  CHECK(pixel_is(img, 100, 50 + 30, kBackground));  // the particle 20 mm off the plane
  CHECK(pixel_is(img, 0, 0, kBackground));
}

TEST_CASE("axial cross-section puts the axis to the right", "[analysis]") {
  // Axis y, up z: right = +y, normal = axis x up = +x. B 40 mm along the axis.
  const Positions pos{{0, 0, 0}, {0, 0.04, 0}};
  const std::vector<int> species{0, 1};
  SliceSpec s = spec(SliceKind::axial);
  s.default_radius = 0.005;
  const RgbImage img = render_cross_section(pos, species, {}, {0, 1, 0}, {0, 0, 0}, s);
  REQUIRE(img.width == 200);
  REQUIRE(img.height == 100);
  CHECK(pixel_is(img, 100, 50, kColourA));
  CHECK(pixel_is(img, 140, 50, kColourB));
  CHECK(pixel_is(img, 120, 50, kBackground));
}

TEST_CASE("picture input errors are refused and leave no file", "[analysis]") {
  const std::string path = tmp_path("refused.png");
  std::filesystem::remove(path);
  SliceSpec s = spec(SliceKind::radial);
  CHECK_THROWS_WITH(write_cross_section_png({{0, 0, 0}}, {0}, {}, {1, 0, 0}, {0, 0, 0}, s, path),
                    Catch::Contains("default_radius"));
  s.default_radius = 0.01;
  CHECK_THROWS_WITH(write_cross_section_png({{0, 0, 0}}, {0}, {0.01, 0.01}, {1, 0, 0}, {0, 0, 0}, s, path),
                    Catch::Contains("radii"));
  CHECK_THROWS_WITH(write_cross_section_png({{0, 0, 0}}, {3}, {}, {1, 0, 0}, {0, 0, 0}, s, path),
                    Catch::Contains("species"));
  s.up = {1, 0, 0};
  CHECK_THROWS_WITH(write_cross_section_png({{0, 0, 0}}, {0}, {}, {1, 0, 0}, {0, 0, 0}, s, path),
                    Catch::Contains("parallel"));
  s = spec(SliceKind::radial);
  s.metres_per_pixel = 1e-9;
  CHECK_THROWS_WITH(picture_size(s), Catch::Contains("16384"));
  CHECK_FALSE(std::filesystem::exists(path));
}

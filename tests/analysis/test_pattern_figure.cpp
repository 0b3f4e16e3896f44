// The labelled pattern pictures: the wall outline where the picture's plane
// cuts a mesh (against the closed-form section of a cube), its drawing, the
// scale bar's length, and the figure files gnuplot draws.
#include "tumble/source_paths.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "analysis/gnuplot_runner.hpp"
#include "analysis/pattern_figure.hpp"
#include "analysis/section_outline.hpp"
#include "io/png_file.hpp"

using namespace tumble::analysis;
using tumble::io::read_png;
using tumble::io::RgbImage;

namespace {

// The cube [-a, a]^3 about `c` as 12 triangles.
void cube(double a, const Vec3& c, std::vector<Vec3>& v, std::vector<std::array<int, 3>>& t) {
  v.clear();
  for (int k = 0; k < 8; ++k)
    v.push_back({c[0] + (k & 1 ? a : -a), c[1] + (k & 2 ? a : -a), c[2] + (k & 4 ? a : -a)});
  t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
       {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
}

SliceSpec radial_spec(double offset) {
  SliceSpec s;
  s.kind = SliceKind::radial;
  s.up = {0, 1, 0};
  s.offset = offset;
  s.half_thickness = 0.001;
  s.metres_per_pixel = 0.001;
  s.view_width = 0.1;
  s.view_height = 0.1;
  s.default_radius = 0.002;
  return s;
}

bool coloured(const RgbImage& img, int i, int j, const std::uint8_t* c) {
  const std::size_t o = (static_cast<std::size_t>(j) * img.width + i) * 3;
  return img.rgb[o] == c[0] && img.rgb[o + 1] == c[1] && img.rgb[o + 2] == c[2];
}

std::string tmp_dir(const std::string& name) {
  const std::string dir = std::string(TUMBLE_TEST_TMP) + "/" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("the section of a cube by the picture's plane is its square", "[analysis]") {
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;
  const double a = 0.02;
  const Vec3 centre{0.1, -0.2, 0.3}, axis{0, 0, 2};  // axis need not be a unit vector
  cube(a, centre, v, t);
  for (double offset : {0.0, 0.7 * a, -0.3 * a}) {
    const auto segments = section_outline(v, t, axis, centre, radial_spec(offset));
    double length = 0;
    for (const OutlineSegment& s : segments) {
      length += std::hypot(s.u1 - s.u0, s.v1 - s.v0);
      // Both ends on the square's boundary |u| = a or |v| = a, inside it.
      for (auto [u, w] : {std::pair{s.u0, s.v0}, std::pair{s.u1, s.v1}}) {
        CHECK(std::max(std::fabs(u), std::fabs(w)) == Approx(a).margin(1e-15));
      }
    }
    INFO("offset " << offset);
    CHECK(length == Approx(8 * a).epsilon(1e-12));  // the perimeter, 4 sides of 2a
  }
  CHECK(section_outline(v, t, axis, centre, radial_spec(1.5 * a)).empty());  // the plane misses it
  t.push_back({0, 1, 8});
  CHECK_THROWS_WITH(section_outline(v, t, axis, centre, radial_spec(0.0)), Catch::Matchers::Contains("corner 8"));
}

TEST_CASE("an outline is drawn where it lies, at its width, and clipped", "[analysis]") {
  const SliceSpec s = radial_spec(0.0);
  RgbImage img = render_cross_section({}, {}, {}, {0, 0, 1}, {0, 0, 0}, s);
  REQUIRE(img.width == 100);
  const std::uint8_t black[3] = {0, 0, 0};
  // A horizontal segment 10 mm above the centre: pixel row 40 (rows from
  // the top; the centre is at the boundary of rows 49 and 50).
  draw_outline(img, {{-0.02, 0.0095, 0.02, 0.0095}}, s, black, 3.0);
  CHECK(coloured(img, 50, 40, black));
  CHECK(coloured(img, 50, 39, black));
  CHECK(coloured(img, 50, 41, black));
  CHECK_FALSE(coloured(img, 50, 43, black));
  CHECK_FALSE(coloured(img, 50, 37, black));
  CHECK_FALSE(coloured(img, 80, 40, black));  // beyond its end
  // A segment of a million kilometres through the picture: clipped to it,
  // drawn across it, and quickly (the drawing is bounded by the picture).
  RgbImage big = render_cross_section({}, {}, {}, {0, 0, 1}, {0, 0, 0}, s);
  draw_outline(big, {{-1e9, -0.0005, 1e9, -0.0005}}, s, black, 2.0);
  CHECK(coloured(big, 0, 50, black));
  CHECK(coloured(big, 99, 50, black));
  CHECK_FALSE(coloured(big, 50, 45, black));
  // Wholly outside: nothing drawn.
  RgbImage none = render_cross_section({}, {}, {}, {0, 0, 1}, {0, 0, 0}, s);
  draw_outline(none, {{1.0, 1.0, 2.0, 2.0}}, s, black, 2.0);
  CHECK(none.rgb == render_cross_section({}, {}, {}, {0, 0, 1}, {0, 0, 0}, s).rgb);
}

TEST_CASE("the scale bar is 1, 2 or 5 times a power of ten, at most a fifth of the view", "[analysis]") {
  CHECK(scale_bar_mm(540.0) == Approx(100.0));
  CHECK(scale_bar_mm(500.0) == Approx(100.0));
  CHECK(scale_bar_mm(499.0) == Approx(50.0));
  CHECK(scale_bar_mm(54.0) == Approx(10.0));
  CHECK(scale_bar_mm(25.0) == Approx(5.0));
  CHECK(scale_bar_mm(9.0) == Approx(1.0));
  CHECK(scale_bar_mm(1000.0) == Approx(200.0));
  CHECK(scale_bar_mm(0.3) == Approx(0.05));
  CHECK_THROWS(scale_bar_mm(0.0));
}

TEST_CASE("a pattern figure is drawn by gnuplot with its layer and script kept", "[analysis]") {
  if (detail::gnuplot_binary().empty()) {
    WARN("gnuplot not found at configure time: figure test skipped");
    return;
  }
  const std::string dir = tmp_dir("figure");
  const SliceSpec s = radial_spec(0.0);
  const RgbImage layer = render_cross_section({{0.0, 0.0, 0.0}}, {1}, {0.01}, {0, 0, 1}, {0, 0, 0}, s);
  FigureText text;
  text.title_lines = {"tumble: a_case.toml with fill.seed=2", "radial pattern at revolution 0.500"};
  text.x_label = "across the axis";
  text.y_label = "up";
  text.keys = {{"species A", {31, 119, 180}, KeyMark::disc}, {"vessel (section)", {110, 110, 110}, KeyMark::line}};
  std::string message;
  const std::string png = dir + "/radial_rev00.500.png";
  REQUIRE(write_pattern_figure(layer, centred_frame(layer, s), text, png, &message));
  const RgbImage figure = read_png(png);
  CHECK(figure.width >= 640);  // the picture with room for the labels, not the bare layer
  CHECK(read_png(dir + "/layers/radial_rev00.500.png").rgb == layer.rgb);
  std::ifstream in(dir + "/layers/radial_rev00.500.gp");
  const std::string script((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK_THAT(script, Catch::Matchers::Contains("'tumble: a_case.toml with fill.seed=2' . \"\\n\" . 'radial pattern"));
  CHECK_THAT(script, Catch::Matchers::Contains("'20 mm'"));  // the scale bar of a 100 mm view
  CHECK_THAT(script, Catch::Matchers::Contains("'across the axis [mm]'"));
  CHECK_THAT(script, Catch::Matchers::Contains("title 'vessel (section)'"));
  // `gnuplot radial_rev00.500.gp` in layers/ redraws ../radial_rev00.500.png.
  std::filesystem::remove(png);
  const std::string command = "cd '" + dir + "/layers' && '" + detail::gnuplot_binary() + "' radial_rev00.500.gp 2>&1";
  CHECK(std::system(command.c_str()) == 0);
  CHECK(read_png(png).rgb == figure.rgb);
}

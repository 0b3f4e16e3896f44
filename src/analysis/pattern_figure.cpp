// analysis/pattern_figure: the annotated pattern picture (see the header).
#include "analysis/pattern_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "analysis/gnuplot_runner.hpp"
#include "io/atomic_file.hpp"

namespace tumble::analysis {
namespace {

std::string number(double v) { return detail::gnuplot_number(v); }

std::string hex_colour(const std::uint8_t c[3]) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

// Lines joined by gnuplot's "\n" (a double-quoted escape between
// single-quoted literals, so that the lines themselves need no escaping).
std::string joined_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : " . \"\\n\" . ") + detail::gnuplot_quote(l);
  return out.empty() ? "''" : out;
}

}  // namespace

double scale_bar_mm(double extent_mm) {
  if (!std::isfinite(extent_mm) || !(extent_mm > 0.0)) throw std::invalid_argument("scale bar: extent must be positive");
  const double target = extent_mm / 5.0;
  double decade = std::pow(10.0, std::floor(std::log10(target)));
  double best = decade;
  for (double f : {1.0, 2.0, 5.0, 10.0})
    if (f * decade <= target * (1.0 + 1e-12)) best = f * decade;
  return best;
}

FigureFrame centred_frame(const io::RgbImage& layer, const SliceSpec& slice) {
  const double mm_per_px = slice.metres_per_pixel * 1e3;
  return {mm_per_px, -0.5 * layer.width * mm_per_px, -0.5 * layer.height * mm_per_px};
}

bool write_pattern_figure(const io::RgbImage& layer, const FigureFrame& frame, const FigureText& text,
                          const std::string& png_path, std::string* message) {
  namespace fs = std::filesystem;
  try {
    const fs::path final_path(png_path);
    const fs::path layers = final_path.parent_path() / "layers";
    fs::create_directories(layers);
    const std::string stem = final_path.stem().string();
    const std::string layer_name = stem + ".png", script_name = stem + ".gp";
    io::write_png((layers / layer_name).string(), layer);

    const double mm_per_px = frame.mm_per_px;
    const double width_mm = layer.width * mm_per_px, height_mm = layer.height * mm_per_px;
    const double u0 = frame.u_min_mm, v0 = frame.v_min_mm, u1 = u0 + width_mm, v1 = v0 + height_mm;
    const double bar = scale_bar_mm(width_mm);
    const double bar_x = u0 + 0.05 * width_mm, bar_y = v0 + 0.05 * height_mm;
    std::string keys;
    for (const FigureKey& k : text.keys)
      keys += ", \\\n     NaN with " +
              std::string(k.mark == KeyMark::line ? "lines lw 3" : k.mark == KeyMark::disc ? "points pt 7 ps 2" : "points pt 5 ps 2") +
              " lc rgb '" +
              hex_colour(k.colour) + "' title " + detail::gnuplot_quote(k.label);
    // The figure is the picture's size plus room for the title, the axes and
    // the legend; the image keeps one screen pixel per layer pixel or more.
    const int fig_w = std::max(640, layer.width + 160);
    const int fig_h = std::max(640, layer.height + 200 + 18 * static_cast<int>(text.title_lines.size()));
    const std::string script =
        "# tumble pattern picture: the layer " + layer_name + " on axes in mm, with its labels.\n"
        "# Run `gnuplot " + script_name + "` in this folder to redraw ../" + stem + ".png.\n" +
        detail::gnuplot_png_preamble("../" + stem + ".png", fig_w, fig_h) +
        "set title " + joined_lines(text.title_lines) + " noenhanced\n"
        "set xlabel " + detail::gnuplot_quote(text.x_label + " [mm]") + " noenhanced\n"
        "set ylabel " + detail::gnuplot_quote(text.y_label + " [mm]") + " noenhanced\n"
        "set size ratio -1\n"
        "set xrange [" + number(u0) + ":" + number(u1) + "]\n"
        "set yrange [" + number(v0) + ":" + number(v1) + "]\n"
        "set tics out nomirror\n"
        "set key outside below center horizontal noenhanced\n"
        "set bmargin 7\n"  // room for the x label above the legend
        // The scale bar on a white box, readable over a dark slice too.
        "set object 1 rectangle from " + number(bar_x - 0.02 * width_mm) + "," + number(bar_y - 0.025 * height_mm) +
        " to " + number(bar_x + bar + 0.02 * width_mm) + "," + number(bar_y + 0.06 * height_mm) +
        " front fillcolor rgb 'white' fillstyle solid 0.85 noborder\n"
        "set arrow 1 from " + number(bar_x) + "," + number(bar_y) + " to " + number(bar_x + bar) + "," +
        number(bar_y) + " nohead lw 4 lc rgb 'black' front\n"
        "set label 1 " + detail::gnuplot_quote(number(bar) + " mm") + " at " + number(bar_x + 0.5 * bar) + "," +
        number(bar_y + 0.025 * height_mm) + " center front\n"
        "plot " + detail::gnuplot_quote(layer_name) + " binary filetype=png dx=" + number(mm_per_px) + " dy=" +
        number(mm_per_px) + " origin=(" + number(u0 + 0.5 * mm_per_px) + "," + number(v0 + 0.5 * mm_per_px) +
        ") with rgbimage notitle" + keys + "\n";  // origin: the centre of the lower left pixel
    io::write_file_atomically((layers / script_name).string(), script);
    std::string why;
    if (detail::render_with_gnuplot((layers / script_name).string(), png_path, &why)) return true;
    io::write_png(png_path, layer);  // the bare picture rather than none
    if (message) *message = why;
    return false;
  } catch (const std::exception& e) {
    if (message) *message = e.what();
    return false;
  }
}

}  // namespace tumble::analysis

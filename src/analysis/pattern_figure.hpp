// analysis/pattern_figure: a pattern picture (or a geometry slice) that
// explains itself. The bare picture (beads and the wall outline,
// analysis/pattern_picture and section_outline) is kept as a layer, and
// gnuplot draws it on axes in mm with a title (the run and what differs
// from its case file), the revolution and time, which plane is shown and
// where it lies, a scale bar, and a legend of the species colours and the
// outlines.
//
// Files, for <dir>/<stem>.png: the layer <dir>/layers/<stem>.png and the
// script <dir>/layers/<stem>.gp (it names the layer by file name and writes
// ../<stem>.png, so `gnuplot <stem>.gp` in layers/ redraws the figure, and
// can be restyled). Without gnuplot, or if it fails, <dir>/<stem>.png is the
// layer itself and the function returns false with the reason.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/pattern_picture.hpp"
#include "io/png_file.hpp"

namespace tumble::analysis {

// How a legend entry is drawn: a disc (a species), a square (an area, such
// as a grid's solid), a line (an outline or contour).
enum class KeyMark { disc, square, line };

struct FigureKey {
  std::string label;
  std::uint8_t colour[3];
  KeyMark mark;
};

struct FigureText {
  std::vector<std::string> title_lines;  // drawn above the picture, first line first
  std::string x_label, y_label;          // the axes, without the unit (mm is added)
  std::vector<FigureKey> keys;           // the legend, below the picture
};

// Where the layer lies on the figure's axes: mm per pixel and the lower
// left corner of its lower left pixel, mm.
struct FigureFrame {
  double mm_per_px = 1.0;
  double u_min_mm = 0.0, v_min_mm = 0.0;
};
// A pattern picture's frame: centred on the plane's centre point.
FigureFrame centred_frame(const io::RgbImage& layer, const SliceSpec& slice);

// The length of the scale bar for a view `extent_mm` wide: the largest of
// 1, 2, 5 x 10^k mm not above a fifth of it.
double scale_bar_mm(double extent_mm);

bool write_pattern_figure(const io::RgbImage& layer, const FigureFrame& frame, const FigureText& text,
                          const std::string& png_path, std::string* message);

}  // namespace tumble::analysis

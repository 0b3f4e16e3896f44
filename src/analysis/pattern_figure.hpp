// analysis/pattern_figure: a pattern picture that explains itself. The bare
// picture (beads and the wall outline, analysis/pattern_picture and
// section_outline) is kept as a layer, and gnuplot draws it on axes in mm
// with a title (the run and what differs from its case file), the
// revolution and time, which plane is shown and where it lies, a scale bar,
// and a legend of the species colours and the outlines.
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

struct FigureKey {
  std::string label;
  std::uint8_t colour[3];
  bool line;  // a line (outline) rather than a disc (species)
};

struct FigureText {
  std::vector<std::string> title_lines;  // drawn above the picture, first line first
  std::string x_label, y_label;          // the axes, without the unit (mm is added)
  std::vector<FigureKey> keys;           // the legend, below the picture
};

// The length of the scale bar for a view `extent_mm` wide: the largest of
// 1, 2, 5 x 10^k mm not above a fifth of it.
double scale_bar_mm(double extent_mm);

bool write_pattern_figure(const io::RgbImage& layer, const SliceSpec& slice, const FigureText& text,
                          const std::string& png_path, std::string* message);

}  // namespace tumble::analysis

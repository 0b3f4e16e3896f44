// analysis/gnuplot_runner: renders a gnuplot script into a PNG atomically.
// The script must `set output outfile` (a gnuplot variable this runner sets
// to the temporary name) so that the kept .gp file still renders to its final
// path when a user runs `gnuplot file.gp` by hand.
#pragma once
#include <string>

namespace tumble::analysis::detail {

// Path of the gnuplot binary found at configure time (TUMBLE_GNUPLOT), or ""
// when there is none or it is no longer executable.
std::string gnuplot_binary();

// Runs gnuplot on `script_path` with outfile set to a temporary name, checks
// the PNG is non-empty, renames it to `png_path`. Returns false with the
// reason (gnuplot's own messages included) in *message; never throws.
bool render_with_gnuplot(const std::string& script_path, const std::string& png_path, std::string* message);

// `v` as the plots write numbers into their data and scripts (%.10g).
std::string gnuplot_number(double v);

// `text` as a gnuplot single-quoted string literal.
std::string gnuplot_quote(const std::string& text);

// The terminal lines every tumble plot starts with: pngcairo when this
// gnuplot has it, else the libgd png terminal.
std::string gnuplot_png_preamble(const std::string& png_path, int width_px, int height_px);

}  // namespace tumble::analysis::detail

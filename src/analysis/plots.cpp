#include "analysis/plots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include "analysis/gnuplot_runner.hpp"
#include "io/atomic_file.hpp"

namespace tumble::analysis {
namespace {

using detail::gnuplot_quote;

struct Series {
  const char* label;
  const char* colour;
};
// Same colour per index in every plot of the project.
const Series kSeries[3] = {{"full (3-D cells)", "#1f77b4"}, {"axial (slabs)", "#ff7f0e"}, {"radial (columns)", "#2ca02c"}};

std::string base_of(const std::string& png_path) {
  const std::string ext = ".png";
  if (png_path.size() > ext.size() && png_path.compare(png_path.size() - ext.size(), ext.size(), ext) == 0)
    return png_path.substr(0, png_path.size() - ext.size());
  return png_path;
}

std::string number(double v) { return detail::gnuplot_number(v); }

// A value gnuplot skips ("set datafile missing") when not usable.
std::string cell(bool usable, double v) { return usable && std::isfinite(v) ? number(v) : "?"; }

// Writes data and script, then renders. `columns_used[c]` says whether
// column c + 2 of the data has a usable value (gnuplot stops on a curve with
// none); `extra_plot` is appended to the plot command.
bool render(const std::string& png_path, const std::string& data, const std::string& settings,
            const bool columns_used[3], const std::string& extra_plot, const char* style,
            std::string* message) {
  try {
    const std::string base = base_of(png_path);
    const std::string data_path = base + ".dat";
    const std::string script_path = base + ".gp";
    // The script names its data and its image by file name alone, and is
    // run in its own folder (render_with_gnuplot), so `gnuplot mixing.gp`
    // re-renders it from inside the run directory, wherever that was moved.
    const std::string data_name = std::filesystem::path(data_path).filename().string();
    const std::string png_name = std::filesystem::path(png_path).filename().string();
    std::string plot;
    for (int c = 0; c < 3; ++c) {
      if (!columns_used[c]) continue;
      plot += std::string(plot.empty() ? "plot " : ", \\\n     ") + gnuplot_quote(data_name) + " using 1:" +
              std::to_string(c + 2) + " with " + style + " lw 2 pt 7 ps 0.7 lc rgb '" + kSeries[c].colour +
              "' title '" + kSeries[c].label + "'";
    }
    if (plot.empty()) {
      if (message) *message = "nothing to plot in " + png_path + ": no usable values";
      return false;
    }
    const std::string script = "# tumble analysis plot; data in " + data_name + "; run: gnuplot " +
                               std::filesystem::path(script_path).filename().string() + " in this folder\n" +
                               detail::gnuplot_png_preamble(png_name, 1000, 650) +
                               "set datafile missing '?'\nset grid\nset key outside right top\n" + settings +
                               plot + extra_plot + "\n";
    io::write_file_atomically(data_path, data);
    io::write_file_atomically(script_path, script);
    return detail::render_with_gnuplot(script_path, png_path, message);
  } catch (const std::exception& e) {
    if (message) *message = e.what();
    return false;
  }
}

bool plot_curves(const std::vector<MixingSample>& samples, const std::string& png_path,
                 const std::string& title, std::string* message, const IndexRates* fits) {
  const IndexResult MixingSample::*members[3] = {&MixingSample::full, &MixingSample::axial, &MixingSample::radial};
  std::string data = "# revolutions lacey axial_lacey radial_lacey ('?' = index not available)\n";
  bool used[3] = {false, false, false};
  double n_max = 0.0;
  for (const MixingSample& s : samples) {
    if (!std::isfinite(s.revolutions)) continue;
    n_max = std::max(n_max, s.revolutions);
    data += number(s.revolutions);
    for (int c = 0; c < 3; ++c) {
      const IndexResult& r = s.*members[c];
      used[c] = used[c] || r.ok();
      data += " " + cell(r.ok(), r.lacey);
    }
    data += '\n';
  }
  std::string extra;
  if (fits) {
    const RateFit* f[3] = {&fits->full, &fits->axial, &fits->radial};
    for (int c = 0; c < 3; ++c) {
      if (!used[c]) continue;
      if (!f[c]->ok) {
        // No line for a fit that failed (one at its bound would draw as a
        // flat line and read as a result): a dashed key entry says why.
        extra += ", \\\n     keyentry with lines dt 2 lw 1.5 lc rgb '" + std::string(kSeries[c].colour) +
                 "' title " + gnuplot_quote("no fit: " + f[c]->message);
        continue;
      }
      extra += ", \\\n     [0:" + number(std::max(n_max, 1e-9)) + "] 1 - (1 - (" + number(f[c]->m0) +
               "))*exp(-(" + number(f[c]->k) + ")*x) with lines lw 1.5 lc rgb '" + kSeries[c].colour +
               "' title sprintf('fit: k = %.3g /rev, M0 = %.2f', " + number(f[c]->k) + ", " + number(f[c]->m0) + ")";
    }
  }
  const std::string settings = "set title " + gnuplot_quote(title) +
                               " noenhanced\nset xlabel 'revolutions N'\nset ylabel 'Lacey index M'\n"
                               "set samples 400\n";
  // With fits the data are points and the model the line through them.
  return render(png_path, data, settings, used, extra, fits ? "points" : "linespoints", message);
}

}  // namespace

bool plot_mixing_curves(const std::vector<MixingSample>& samples, const std::string& png_path,
                        const std::string& title, std::string* message) {
  return plot_curves(samples, png_path, title, message, nullptr);
}

bool plot_mixing_curves(const std::vector<MixingSample>& samples, const std::string& png_path,
                        const std::string& title, std::string* message, const IndexRates& fits) {
  return plot_curves(samples, png_path, title, message, &fits);
}

bool plot_rate_vs_parameter(const std::vector<double>& xs, const std::vector<IndexRates>& rates,
                            const std::string& x_label, const std::string& png_path,
                            const std::string& title, std::string* message) {
  if (xs.size() != rates.size()) {
    if (message)
      *message = "rate plot " + png_path + ": " + std::to_string(xs.size()) + " parameter values but " +
                 std::to_string(rates.size()) + " rate sets";
    return false;
  }
  std::vector<std::size_t> order(xs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (double x : xs)
    if (!std::isfinite(x)) {
      if (message) *message = "rate plot " + png_path + ": a parameter value is not finite";
      return false;
    }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return xs[a] < xs[b]; });
  std::string data = "# parameter k_full k_axial k_radial (per revolution; '?' = fit not ok)\n";
  bool used[3] = {false, false, false};
  for (std::size_t i : order) {
    const RateFit* f[3] = {&rates[i].full, &rates[i].axial, &rates[i].radial};
    data += number(xs[i]);
    for (int c = 0; c < 3; ++c) {
      used[c] = used[c] || f[c]->ok;
      data += " " + cell(f[c]->ok, f[c]->k);
    }
    data += '\n';
  }
  const std::string settings = "set title " + gnuplot_quote(title) + " noenhanced\nset xlabel " +
                               gnuplot_quote(x_label) + " noenhanced\nset ylabel 'mixing rate k (1/rev)'\n"
                               "set yrange [0:*]\n";
  return render(png_path, data, settings, used, "", "linespoints", message);
}

}  // namespace tumble::analysis

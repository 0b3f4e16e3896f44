// analysis/plots: mixing curves of a run and mixing rates of a sweep, drawn
// by gnuplot. Next to each PNG its data (<base>.dat) and script (<base>.gp,
// <base> = png_path without ".png") are kept, so a user can restyle a plot
// and rerun `gnuplot <base>.gp`. Without gnuplot the data and script are
// still written and the functions return false with a message. They never
// throw: any failure is a false return with *message set (message may be null).
#pragma once
#include <string>
#include <vector>

#include "analysis/mixing_indices.hpp"
#include "analysis/mixing_rate.hpp"

namespace tumble::analysis {

// Lacey index (full, axial, radial) vs revolutions. Samples whose index
// status is not ok are left out of that curve; an index with no usable
// sample has no curve.
bool plot_mixing_curves(const std::vector<MixingSample>& samples, const std::string& png_path,
                        const std::string& title, std::string* message);
// The same with the fitted model 1 - (1 - M0) e^{-kN} of each index whose fit
// is ok drawn as a line through the data (then shown as points), k and M0
// given in the legend.
bool plot_mixing_curves(const std::vector<MixingSample>& samples, const std::string& png_path,
                        const std::string& title, std::string* message, const IndexRates& fits);

// Mixing rate k of each index against a sweep parameter (points sorted by x;
// fits that are not ok are left out).
bool plot_rate_vs_parameter(const std::vector<double>& xs, const std::vector<IndexRates>& rates,
                            const std::string& x_label, const std::string& png_path,
                            const std::string& title, std::string* message);

}  // namespace tumble::analysis

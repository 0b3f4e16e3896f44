// analysis/time_series: the files a run leaves for `tumble analyze` and sweep
// summaries: the mixing time series (one row per sample) and the fitted
// rates (one row per index). Formats are documented in docs/analysis.md.
// Both are written atomically (io/atomic_file) and read back by column name,
// so added columns do not break old readers. The CSV dialect is io's
// (io/csv_reader, io/csv_writer).
#pragma once
#include <string>
#include <vector>

#include "analysis/mixing_indices.hpp"
#include "analysis/mixing_rate.hpp"

namespace tumble::analysis {

// Column names of the time series, in file order. The first nine are
// revolutions,time_s,lacey,rsd,axial_lacey,axial_rsd,radial_lacey,radial_rsd,cells_used.
const std::vector<std::string>& time_series_columns();

// The CSV text (header + one row per sample, 17 significant digits).
// Throws std::invalid_argument if a value is not finite.
std::string format_time_series(const std::vector<MixingSample>& samples);
void write_time_series_csv(const std::string& path, const std::vector<MixingSample>& samples);
// Throws std::runtime_error naming the file, line and column on bad content.
std::vector<MixingSample> read_time_series_csv(const std::string& path);
// The same for the text of such a file (a checkpoint keeps it); `label`
// names it in errors.
std::vector<MixingSample> parse_time_series(const std::string& text, const std::string& label);

// Rates file: header index,k,k_stderr,m0,rms_residual,points,ok,message and
// rows full, axial, radial (k_stderr empty where not defined; files without
// that column, from before 2026-12-16, still read).
std::string format_rates(const IndexRates& rates);
void write_rates_csv(const std::string& path, const IndexRates& rates);
IndexRates read_rates_csv(const std::string& path);

}  // namespace tumble::analysis

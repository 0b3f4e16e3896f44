#include "analysis/time_series.hpp"

#include <cmath>

#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/csv_reader.hpp"
#include "io/csv_writer.hpp"

namespace tumble::analysis {
namespace {

using io::CsvTable;

struct IndexColumns {
  const char* prefix;
  IndexResult MixingSample::*member;
};
const IndexColumns kIndices[] = {
    {"", &MixingSample::full}, {"axial_", &MixingSample::axial}, {"radial_", &MixingSample::radial}};

// Fields of IndexResult after lacey and rsd, in file order.
const char* const kFields[] = {"cells_used", "cells_skipped", "n_mean", "variance", "p", "cell_size", "status"};

std::string col(const IndexColumns& ix, const char* field) { return std::string(ix.prefix) + field; }

std::string field_text(const IndexResult& r, const std::string& field, const std::string& name) {
  if (field == "lacey") return io::csv_finite_number(r.lacey, name);
  if (field == "rsd") return io::csv_finite_number(r.rsd, name);
  if (field == "cells_used") return std::to_string(r.cells_used);
  if (field == "cells_skipped") return std::to_string(r.cells_skipped);
  if (field == "n_mean") return io::csv_finite_number(r.n_mean, name);
  if (field == "variance") return io::csv_finite_number(r.variance, name);
  if (field == "p") return io::csv_finite_number(r.p, name);
  if (field == "cell_size") return io::csv_finite_number(r.cell_size, name);
  return to_string(r.status);
}

void read_field(const CsvTable& t, std::size_t row, IndexResult& r, const std::string& field,
                const std::string& name) {
  if (field == "lacey") r.lacey = t.finite_number(row, name);
  else if (field == "rsd") r.rsd = t.finite_number(row, name);
  else if (field == "cells_used") r.cells_used = t.integer(row, name);
  else if (field == "cells_skipped") r.cells_skipped = t.integer(row, name);
  else if (field == "n_mean") r.n_mean = t.finite_number(row, name);
  else if (field == "variance") r.variance = t.finite_number(row, name);
  else if (field == "p") r.p = t.finite_number(row, name);
  else if (field == "cell_size") r.cell_size = t.finite_number(row, name);
  else {
    try {
      r.status = index_status_from_string(t.text(row, name));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(t.where(row) + "column '" + name + "': " + e.what());
    }
  }
}

// (column name, which index, field) in file order.
struct Column {
  std::string name;
  const IndexColumns* index;  // null for revolutions and time_s
  std::string field;
};

const std::vector<Column>& columns() {
  static const std::vector<Column> cols = [] {
    std::vector<Column> c{{"revolutions", nullptr, ""}, {"time_s", nullptr, ""}};
    for (const IndexColumns& ix : kIndices) {
      c.push_back({col(ix, "lacey"), &ix, "lacey"});
      c.push_back({col(ix, "rsd"), &ix, "rsd"});
    }
    for (const char* f : kFields)
      for (const IndexColumns& ix : kIndices) c.push_back({col(ix, f), &ix, f});
    return c;
  }();
  return cols;
}

const char* const kRateIndexNames[] = {"full", "axial", "radial"};
RateFit IndexRates::*const kRateMembers[] = {&IndexRates::full, &IndexRates::axial, &IndexRates::radial};

}  // namespace

const std::vector<std::string>& time_series_columns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Column& c : columns()) n.push_back(c.name);
    return n;
  }();
  return names;
}

std::string format_time_series(const std::vector<MixingSample>& samples) {
  std::string out;
  for (const Column& c : columns()) out += (out.empty() ? "" : ",") + c.name;
  out += '\n';
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const MixingSample& s = samples[i];
    const std::string where = "sample " + std::to_string(i) + " ";
    bool first = true;
    for (const Column& c : columns()) {
      if (!first) out += ',';
      first = false;
      if (c.name == "revolutions") out += io::csv_finite_number(s.revolutions, where + c.name);
      else if (c.name == "time_s") out += io::csv_finite_number(s.time_s, where + c.name);
      else out += field_text(s.*(c.index->member), c.field, where + c.name);
    }
    out += '\n';
  }
  return out;
}

void write_time_series_csv(const std::string& path, const std::vector<MixingSample>& samples) {
  io::write_file_atomically(path, format_time_series(samples));
}

namespace {

std::vector<MixingSample> samples_of(const CsvTable& t) {
  t.require_columns(time_series_columns());
  std::vector<MixingSample> samples(t.rows.size());
  for (std::size_t row = 0; row < t.rows.size(); ++row) {
    MixingSample& s = samples[row];
    s.revolutions = t.finite_number(row, "revolutions");
    s.time_s = t.finite_number(row, "time_s");
    for (const Column& c : columns())
      if (c.index) read_field(t, row, s.*(c.index->member), c.field, c.name);
  }
  return samples;
}

}  // namespace

std::vector<MixingSample> read_time_series_csv(const std::string& path) { return samples_of(io::read_csv(path)); }

std::vector<MixingSample> parse_time_series(const std::string& text, const std::string& label) {
  return samples_of(io::parse_csv(text, label));
}

std::string format_rates(const IndexRates& rates) {
  std::string out = "index,k,k_stderr,m0,rms_residual,points,ok,message\n";
  for (int i = 0; i < 3; ++i) {
    const RateFit& f = rates.*kRateMembers[i];
    const std::string name = kRateIndexNames[i];
    // k_stderr is empty where the fit cannot give it (fewer than 3 points).
    const std::string stderr_cell = std::isfinite(f.k_stderr) ? io::csv_number(f.k_stderr) : "";
    out += name + ',' + io::csv_finite_number(f.k, name + " k") + ',' + stderr_cell + ',' +
           io::csv_finite_number(f.m0, name + " m0") + ',' +
           io::csv_finite_number(f.rms_residual, name + " rms_residual") + ',' + std::to_string(f.points) + ',' +
           (f.ok ? "true" : "false") + ',' + io::csv_field(f.message) + '\n';
  }
  return out;
}

void write_rates_csv(const std::string& path, const IndexRates& rates) {
  io::write_file_atomically(path, format_rates(rates));
}

IndexRates read_rates_csv(const std::string& path) {
  const CsvTable t = io::read_csv(path);
  t.require_columns({"index", "k", "m0", "rms_residual", "points", "ok", "message"});
  IndexRates rates{};
  bool seen[3] = {false, false, false};
  for (std::size_t row = 0; row < t.rows.size(); ++row) {
    const std::string& name = t.text(row, "index");
    int i = 0;
    while (i < 3 && name != kRateIndexNames[i]) ++i;
    const std::string where = t.where(row);
    if (i == 3) throw std::runtime_error(where + "unknown index '" + name + "' (full, axial or radial)");
    if (seen[i]) throw std::runtime_error(where + "index '" + name + "' appears twice");
    seen[i] = true;
    RateFit& f = rates.*kRateMembers[i];
    f.k = t.finite_number(row, "k");
    // Optional: rates.csv files written before 2026-12-16 have no k_stderr.
    if (t.has_column("k_stderr") && !t.text(row, "k_stderr").empty()) f.k_stderr = t.finite_number(row, "k_stderr");
    f.m0 = t.finite_number(row, "m0");
    f.rms_residual = t.finite_number(row, "rms_residual");
    f.points = t.integer(row, "points");
    const std::string& ok = t.text(row, "ok");
    if (ok != "true" && ok != "false") throw std::runtime_error(where + "column 'ok': expected true or false, got '" + ok + "'");
    f.ok = ok == "true";
    f.message = t.text(row, "message");
  }
  for (int i = 0; i < 3; ++i)
    if (!seen[i]) throw std::runtime_error(path + ": no row for index '" + kRateIndexNames[i] + "'");
  return rates;
}

}  // namespace tumble::analysis

#include "io/csv_writer.hpp"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "io/csv_reader.hpp"

namespace tumble::io {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? "," : "") + names[i];
  return s;
}

void check_columns(const std::string& path, const std::vector<std::string>& columns) {
  if (columns.empty()) throw std::runtime_error(path + ": a CSV table needs at least one column");
  // read_csv trims names and skips lines starting with '#'; a name it would
  // change could not be found again by resume().
  for (const auto& c : columns)
    if (c.empty() || c.find_first_of(",\"\r\n") != std::string::npos || c.front() == ' ' || c.front() == '\t' ||
        c.back() == ' ' || c.back() == '\t')
      throw std::runtime_error(path + ": column name '" + c +
                               "' is empty, holds a comma, quote or line break, or starts or ends with a blank");
  if (columns.front().front() == '#')
    throw std::runtime_error(path + ": first column name '" + columns.front() + "' starts with '#' (a comment)");
}

}  // namespace

std::string csv_number(double value) {
  char buf[40];
  // The same text as printf("%.17g") (the standard defines to_chars with a
  // precision so), without the locale.
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 17);
  return std::string(buf, r.ptr);
}

std::string csv_finite_number(double value, const std::string& what) {
  if (!std::isfinite(value)) throw std::invalid_argument(what + " is not finite; refusing to write it");
  return csv_number(value);
}

std::string csv_field(const std::string& text) {
  const bool blank_end = !text.empty() && (text.front() == ' ' || text.front() == '\t' || text.back() == ' ' ||
                                           text.back() == '\t');
  const bool comment = !text.empty() && text.front() == '#';
  if (!blank_end && !comment && text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

CsvWriter::CsvWriter(std::string path, std::vector<std::string> columns)
    : CsvWriter(std::move(path), std::move(columns), {}) {}

CsvWriter::CsvWriter(std::string path, std::vector<std::string> columns,
                     const std::vector<std::vector<double>>& rows)
    : path_(std::move(path)), columns_(std::move(columns)) {
  check_columns(path_, columns_);
  try {
    open_and_write_header();
    for (const auto& row : rows) write_row(row);
  } catch (...) {
    // A throwing constructor runs no destructor: close the stream here.
    if (file_) std::fclose(std::exchange(file_, nullptr));
    throw;
  }
}

CsvWriter CsvWriter::resume(std::string path, std::vector<std::string> columns, const std::string& key_column,
                            double keep_up_to) {
  std::error_code ec;
  const std::string partial = path + ".partial";
  const std::string source = std::filesystem::exists(partial, ec) ? partial
                             : std::filesystem::exists(path, ec)  ? path
                                                                  : std::string();
  std::vector<std::vector<double>> kept;
  if (!source.empty()) {
    // Read completely before the constructor truncates .partial.
    const CsvTable old = read_csv(source, CsvReadOptions{true});
    if (old.columns != columns)
      throw std::runtime_error(source + ": header '" + joined(old.columns) + "' differs from '" + joined(columns) +
                               "'; cannot continue this table");
    const std::size_t key = old.column_index(key_column);
    for (std::size_t r = 0; r < old.rows.size(); ++r) {
      std::vector<double> row = old.row_numbers(r);
      if (row[key] <= keep_up_to) kept.push_back(std::move(row));
    }
  }
  return CsvWriter(std::move(path), std::move(columns), kept);
}

CsvWriter::CsvWriter(CsvWriter&& other) noexcept
    : path_(std::move(other.path_)),
      columns_(std::move(other.columns_)),
      file_(std::exchange(other.file_, nullptr)),
      rows_(other.rows_) {}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);
}

void CsvWriter::open_and_write_header() {
  file_ = std::fopen(partial_path().c_str(), "wb");
  if (!file_) throw std::runtime_error("cannot write " + partial_path() + ": " + std::strerror(errno));
  const std::string header = joined(columns_) + "\n";
  if (std::fwrite(header.data(), 1, header.size(), file_) != header.size() || std::fflush(file_) != 0)
    throw std::runtime_error("write to " + partial_path() + " failed: " + std::strerror(errno));
}

void CsvWriter::write_row(const std::vector<double>& values) {
  if (!file_) throw std::runtime_error(path_ + ": row written after finish()");
  if (values.size() != columns_.size())
    throw std::runtime_error(path_ + ": row of " + std::to_string(values.size()) + " values, the header has " +
                             std::to_string(columns_.size()) + " columns");
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) line += (i ? "," : "") + csv_number(values[i]);
  line += '\n';
  // One fwrite and a flush per row: a crash leaves whole rows in the kernel's
  // hands, at most the last one torn.
  if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
    throw std::runtime_error("write to " + partial_path() + " failed: " + std::strerror(errno));
  ++rows_;
}

void CsvWriter::finish() {
  if (!file_) return;
  std::FILE* f = std::exchange(file_, nullptr);
  // fsync before rename, so the rename cannot reach the disk before the rows.
  const bool synced = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const bool closed = std::fclose(f) == 0;
  if (!synced || !closed) throw std::runtime_error("finishing " + partial_path() + " failed: " + std::strerror(errno));
  if (std::rename(partial_path().c_str(), path_.c_str()) != 0)
    throw std::runtime_error("cannot rename " + partial_path() + " to " + path_ + ": " + std::strerror(errno));
}

}  // namespace tumble::io

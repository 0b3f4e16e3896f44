// io/csv_writer: numeric tables (mixing index against time, trajectories)
// as CSV: one header line of column names, then rows of numbers printed
// with 17 significant digits so that a value read back is the value written.
// Also the cell formatting (csv_number, csv_field) of the tables written in
// one piece through io/atomic_file (analysis/time_series). io/csv_reader
// reads them all.
//
// A trajectory grows during a run, so it cannot be written in one call like
// the other outputs. Rows go to "<path>.partial", flushed after every row
// (a crash loses at most the row being written); finish() makes the file
// durable and renames it to <path>. Until finish(), an existing <path> is
// left untouched: a run that stops on an error keeps its rows in .partial,
// where resume() finds them after a restart.
#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace tumble::io {

class CsvWriter {
 public:
  // Starts a new table (an old "<path>.partial" is replaced). Column names
  // may not contain commas, quotes or line breaks.
  CsvWriter(std::string path, std::vector<std::string> columns);

  // Continues a table after a restart: keeps the rows of the previous run
  // ("<path>.partial" if it stopped without finish(), else <path>) whose
  // `key_column` is <= keep_up_to (the step or time of the checkpoint), and
  // appends after them. The stored header must equal `columns`. Starts an
  // empty table when neither file exists. A torn last line is dropped.
  static CsvWriter resume(std::string path, std::vector<std::string> columns, const std::string& key_column,
                          double keep_up_to);

  CsvWriter(CsvWriter&& other) noexcept;
  CsvWriter& operator=(CsvWriter&&) = delete;
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  // Closes "<path>.partial" without renaming it (see the file comment).
  ~CsvWriter();

  // Appends one row and flushes it; throws if the count differs from the
  // header or after finish().
  void write_row(const std::vector<double>& values);

  // fsync, close, rename "<path>.partial" to <path>. Throws on failure.
  void finish();

  const std::string& path() const { return path_; }
  std::string partial_path() const { return path_ + ".partial"; }
  std::size_t rows() const { return rows_; }
  const std::vector<std::string>& columns() const { return columns_; }

 private:
  CsvWriter(std::string path, std::vector<std::string> columns, const std::vector<std::vector<double>>& rows);
  void open_and_write_header();

  std::string path_;
  std::vector<std::string> columns_;
  std::FILE* file_ = nullptr;
  std::size_t rows_ = 0;
};

// A number as the writer prints it: 17 significant digits, enough for any
// double to read back bit for bit; "nan", "inf", "-inf" for the others.
std::string csv_number(double value);
// The same for the tables that never hold NaN or inf (mixing time series,
// rates): throws std::invalid_argument naming `what` for such a value.
std::string csv_finite_number(double value, const std::string& what);
// A text cell for read_csv: quoted ("" for a quote inside) only when it
// holds a comma, a quote or a line break, starts or ends with a blank
// (read_csv trims unquoted cells) or starts with '#'.
std::string csv_field(const std::string& text);

}  // namespace tumble::io

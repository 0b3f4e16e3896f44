// io/csv_reader: the one CSV reader of tumble, for every table it writes and
// reads back: the numeric tables of io::CsvWriter (trajectories, resumed on a
// restart), the mixing time series and rates of analysis/time_series, and
// tests. The dialect: comma separated, one header line of column names, a
// field quoted with "..." ("" inside) only when it holds a comma, a quote or
// a line break (a quoted field may span lines). Blank lines and lines that
// start with '#' are skipped; a CRLF line end reads as LF.
//
// Every error names the file and, for a row, its line and the column:
// "mixing.csv:7: column 'time_s': 'abc' is not a number".
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace tumble::io {

// A parsed file: the header and the data rows as text, each row as wide as
// the header (the reader refuses others). Cells are parsed on request, so a
// table may mix text (a status, a message) and numbers.
struct CsvTable {
  std::string path;                            // starts every error message
  std::vector<std::string> columns;            // header names, in file order, unique
  std::vector<std::vector<std::string>> rows;  // data rows, cells as text
  std::vector<std::size_t> lines;              // 1-based line where each row starts

  bool has_column(const std::string& name) const;
  // Throws "<path>: no column 'name'".
  std::size_t column_index(const std::string& name) const;
  // Throws "<path>: missing column(s) a, b" listing every absent name.
  void require_columns(const std::vector<std::string>& names) const;

  // Cell `name` of data row `row`. Errors name the file, line and column.
  const std::string& text(std::size_t row, const std::string& name) const;
  // A number as io::csv_number writes it; "nan", "inf" and "-inf" included.
  double number(std::size_t row, const std::string& name) const;
  // A finite number: "nan" and "inf" are refused before parsing, so no NaN
  // is ever made (and compared) on the host.
  double finite_number(std::size_t row, const std::string& name) const;
  int integer(std::size_t row, const std::string& name) const;

  // Every cell of a row, or of a column, as number().
  std::vector<double> row_numbers(std::size_t row) const;
  std::vector<double> column(const std::string& name) const;

  // "<path>:<line>: " for error messages about data row `row`.
  std::string where(std::size_t row) const;
};

struct CsvReadOptions {
  // A crash can leave the last line half written (no final line break);
  // CsvWriter::resume() drops such a line instead of failing.
  bool drop_torn_last_line = false;
};

// Throws std::runtime_error naming the file for a file that cannot be read,
// has no header, a duplicate or empty column name, an unterminated quote or
// a row whose field count differs from the header's.
CsvTable read_csv(const std::string& path, const CsvReadOptions& options = {});
// The same for text already in memory; `label` stands for the path in errors.
CsvTable parse_csv(const std::string& text, const std::string& label, const CsvReadOptions& options = {});

}  // namespace tumble::io

// analysis/csv: the little CSV dialect of the analysis files: comma
// separated, one header line, fields quoted with "..." ("" inside) only when
// they hold a comma, a quote or a line break. Numbers are written with 17
// significant digits so that a double survives a write/read cycle exactly.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace tumble::analysis::detail {

std::string csv_field(const std::string& text);
// Throws std::invalid_argument naming `what` for a value that is not finite:
// the analysis files never hold NaN or inf.
std::string csv_number(double value, const std::string& what);

// Splits one line; throws std::runtime_error on an unterminated quote.
std::vector<std::string> split_csv_line(const std::string& line);

// A parsed file: header names mapped to column numbers and the data rows,
// each with its 1-based line number for error messages. Blank lines and lines
// starting with '#' are skipped. Throws std::runtime_error naming the file if
// it cannot be read, has no header, a duplicate column or a row whose field
// count differs from the header's.
struct CsvTable {
  std::string path;
  std::map<std::string, std::size_t> column;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> line;
};
CsvTable read_csv(const std::string& path);

// Field `name` of data row `r`, parsed; errors name the file, line and column.
// require_columns throws listing every column of `names` the file lacks.
void require_columns(const CsvTable& table, const std::vector<std::string>& names);
const std::string& csv_text(const CsvTable& table, std::size_t r, const std::string& name);
double csv_double(const CsvTable& table, std::size_t r, const std::string& name);
int csv_int(const CsvTable& table, std::size_t r, const std::string& name);

}  // namespace tumble::analysis::detail

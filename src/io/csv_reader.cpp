#include "io/csv_reader.hpp"

#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tumble::io {
namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(trimmed(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// from_chars: locale-independent, and it accepts "nan"/"inf" as written.
bool parse_number(const std::string& text, double& value) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end && begin != end;
}

}  // namespace

std::size_t CsvTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw std::runtime_error(path + ": no column '" + name + "'");
}

std::vector<double> CsvTable::column(const std::string& name) const {
  const std::size_t c = column_index(name);
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& row : rows) out.push_back(row[c]);
  return out;
}

CsvTable read_csv(const std::string& path, const CsvReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CsvTable table;
  table.path = path;

  std::size_t line_no = 0, pos = 0;
  while (pos < text.size()) {
    const std::size_t eol = text.find('\n', pos);
    const bool torn = eol == std::string::npos;
    const std::string line = text.substr(pos, torn ? std::string::npos : eol - pos);
    pos = torn ? text.size() : eol + 1;
    ++line_no;
    if (torn && options.drop_torn_last_line && line_no > 1) break;
    if (trimmed(line).empty()) continue;
    const std::vector<std::string> c = cells(line);
    const std::string where = path + ":" + std::to_string(line_no) + ": ";
    if (table.columns.empty()) {
      table.columns = c;
      continue;
    }
    if (c.size() != table.columns.size())
      throw std::runtime_error(where + std::to_string(c.size()) + " cells, the header has " +
                               std::to_string(table.columns.size()));
    std::vector<double> row(c.size());
    for (std::size_t i = 0; i < c.size(); ++i)
      if (!parse_number(c[i], row[i]))
        throw std::runtime_error(where + "column '" + table.columns[i] + "': '" + c[i] + "' is not a number");
    table.rows.push_back(std::move(row));
  }
  if (table.columns.empty()) throw std::runtime_error(path + ": empty file, no header");
  return table;
}

}  // namespace tumble::io

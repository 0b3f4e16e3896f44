#include "analysis/csv.hpp"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace tumble::analysis::detail {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_number(double value, const std::string& what) {
  if (!std::isfinite(value)) throw std::invalid_argument(what + " is not finite; refusing to write it");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  return buf;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c != '"') {
        fields.back() += c;
      } else if (i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else {
        quoted = false;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  if (quoted) throw std::runtime_error("unterminated quoted field");
  return fields;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  CsvTable t;
  t.path = path;
  std::string text;
  bool have_header = false;
  std::size_t width = 0;
  for (int number = 1; std::getline(in, text); ++number) {
    if (text.empty() || text == "\r" || text[0] == '#') continue;
    std::vector<std::string> fields;
    try {
      fields = split_csv_line(text);
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " + e.what());
    }
    if (!have_header) {
      for (std::size_t c = 0; c < fields.size(); ++c)
        if (!t.column.emplace(fields[c], c).second)
          throw std::runtime_error(path + ":" + std::to_string(number) + ": duplicate column '" +
                                   fields[c] + "'");
      width = fields.size();
      have_header = true;
      continue;
    }
    if (fields.size() != width)
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " + std::to_string(fields.size()) +
                               " fields, the header has " + std::to_string(width));
    t.rows.push_back(std::move(fields));
    t.line.push_back(number);
  }
  if (!have_header) throw std::runtime_error(path + ": empty file, expected a header line");
  return t;
}

void require_columns(const CsvTable& table, const std::vector<std::string>& names) {
  std::string missing;
  for (const std::string& n : names)
    if (table.column.count(n) == 0) missing += (missing.empty() ? "" : ", ") + n;
  if (!missing.empty()) throw std::runtime_error(table.path + ": missing column(s) " + missing);
}

const std::string& csv_text(const CsvTable& table, std::size_t r, const std::string& name) {
  const auto it = table.column.find(name);
  if (it == table.column.end()) throw std::runtime_error(table.path + ": missing column " + name);
  return table.rows[r][it->second];
}

namespace {
std::runtime_error bad_field(const CsvTable& table, std::size_t r, const std::string& name,
                             const std::string& what) {
  return std::runtime_error(table.path + ":" + std::to_string(table.line[r]) + ": column '" + name +
                            "': " + what + " '" + csv_text(table, r, name) + "'");
}
}  // namespace

double csv_double(const CsvTable& table, std::size_t r, const std::string& name) {
  const std::string& s = csv_text(table, r, name);
  // strtod accepts "nan" and "inf"; refuse them before parsing so no NaN is
  // ever made (and compared) on the host.
  if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos)
    throw bad_field(table, r, name, "not a finite number");
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (*end != '\0' || errno == ERANGE) throw bad_field(table, r, name, "not a finite number");
  return v;
}

int csv_int(const CsvTable& table, std::size_t r, const std::string& name) {
  const std::string& s = csv_text(table, r, name);
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno == ERANGE || v < INT_MIN || v > INT_MAX)
    throw bad_field(table, r, name, "not an integer");
  return static_cast<int>(v);
}

}  // namespace tumble::analysis::detail

#include "io/csv_reader.hpp"

#include <charconv>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string_view>

namespace tumble::io {
namespace {

constexpr const char* blanks = " \t";

std::string_view trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(blanks);
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(blanks);
  return s.substr(first, last - first + 1);
}

// One record of the file: its fields, the line it starts on, and whether it
// ended at the end of the file without a line break (a torn last line).
struct Record {
  std::vector<std::string> fields;
  std::size_t line = 0;
  bool torn = false;
  bool quoted = false;  // some field was quoted: never a blank line
  bool blank() const { return !quoted && fields.size() == 1 && fields[0].empty(); }
};

// Reads records one at a time from the whole text of a file. A quote opens a
// quoted field only at the start of a field, as the writers put it there.
class RecordParser {
 public:
  RecordParser(const std::string& text, const std::string& path) : text_(text), path_(path) {}

  bool done() const { return pos_ >= text_.size(); }

  // Skips a comment line; false when the next line is not one.
  bool skip_comment() {
    if (text_[pos_] != '#') return false;
    const std::size_t eol = text_.find('\n', pos_);
    pos_ = eol == std::string::npos ? text_.size() : eol + 1;
    ++line_;
    return true;
  }

  // Throws for an unterminated quote unless the record is torn and
  // `torn_ok`: then the record is returned with torn = true, to be dropped.
  Record next(bool torn_ok) {
    Record r;
    r.line = line_;
    std::string field;
    bool quoted = false;       // inside a quoted field
    bool was_quoted = false;   // the current field was quoted (keep it as it is)
    bool after_quote = false;  // the quote of the current field has closed
    auto end_field = [&] {
      r.fields.push_back(was_quoted ? field : std::string(trimmed(field)));
      field.clear();
      was_quoted = after_quote = false;
    };
    while (pos_ < text_.size()) {
      const char c = text_[pos_++];
      if (quoted) {
        if (c != '"') {
          if (c == '\n') ++line_;
          field += c;
        } else if (pos_ < text_.size() && text_[pos_] == '"') {
          field += '"';
          ++pos_;
        } else {
          quoted = false;
          after_quote = true;
        }
      } else if (c == ',') {
        end_field();
      } else if (c == '\n') {
        ++line_;
        end_field();
        return r;
      } else if (c == '\r') {
        // CRLF line ends; a bare CR outside quotes carries nothing either.
      } else if (after_quote) {
        if (c != ' ' && c != '\t')
          throw std::runtime_error(path_ + ":" + std::to_string(line_) + ": text after the closing quote of a field");
      } else if (c == '"' && trimmed(field).empty()) {
        field.clear();
        quoted = was_quoted = r.quoted = true;
      } else {
        field += c;
      }
    }
    r.torn = true;
    if (quoted && !torn_ok)
      throw std::runtime_error(path_ + ":" + std::to_string(r.line) + ": unterminated quoted field");
    end_field();
    return r;
  }

 private:
  const std::string& text_;
  const std::string& path_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

// from_chars: locale-independent and exact; it reads "nan" and "inf" as
// csv_number writes them. A leading '+' (hand-written files) is allowed.
bool parse_double(std::string_view text, double& value) {
  text = trimmed(text);
  if (!text.empty() && text[0] == '+') {
    text.remove_prefix(1);
    if (!text.empty() && (text[0] == '+' || text[0] == '-')) return false;
  }
  if (text.empty()) return false;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

}  // namespace

bool CsvTable::has_column(const std::string& name) const {
  for (const auto& c : columns)
    if (c == name) return true;
  return false;
}

std::size_t CsvTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw std::runtime_error(path + ": no column '" + name + "'");
}

void CsvTable::require_columns(const std::vector<std::string>& names) const {
  std::string missing;
  for (const std::string& n : names)
    if (!has_column(n)) missing += (missing.empty() ? "" : ", ") + n;
  if (!missing.empty()) throw std::runtime_error(path + ": missing column(s) " + missing);
}

std::string CsvTable::where(std::size_t row) const {
  return path + ":" + std::to_string(row < lines.size() ? lines[row] : 0) + ": ";
}

const std::string& CsvTable::text(std::size_t row, const std::string& name) const {
  const std::size_t c = column_index(name);
  if (row >= rows.size())
    throw std::out_of_range(path + ": row " + std::to_string(row) + " of " + std::to_string(rows.size()));
  return rows[row][c];
}

namespace {
std::runtime_error bad_cell(const CsvTable& t, std::size_t row, const std::string& name, const char* what) {
  return std::runtime_error(t.where(row) + "column '" + name + "': '" + t.text(row, name) + "' is " + what);
}
}  // namespace

double CsvTable::number(std::size_t row, const std::string& name) const {
  double v = 0;
  if (!parse_double(text(row, name), v)) throw bad_cell(*this, row, name, "not a number");
  return v;
}

double CsvTable::finite_number(std::size_t row, const std::string& name) const {
  const std::string_view s = trimmed(text(row, name));
  double v = 0;
  if (s.find_first_not_of("0123456789+-.eE") != std::string_view::npos || !parse_double(s, v))
    throw bad_cell(*this, row, name, "not a finite number");
  return v;
}

int CsvTable::integer(std::size_t row, const std::string& name) const {
  std::string_view s = trimmed(text(row, name));
  if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
  int v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
    throw bad_cell(*this, row, name, "not an integer");
  return v;
}

std::vector<double> CsvTable::row_numbers(std::size_t row) const {
  std::vector<double> out;
  out.reserve(columns.size());
  for (const std::string& name : columns) out.push_back(number(row, name));
  return out;
}

std::vector<double> CsvTable::column(const std::string& name) const {
  std::vector<double> out;
  out.reserve(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) out.push_back(number(r, name));
  return out;
}

CsvTable read_csv(const std::string& path, const CsvReadOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(path + ": read failed");
  return parse_csv(text, path, options);
}

CsvTable parse_csv(const std::string& text, const std::string& path, const CsvReadOptions& options) {
  CsvTable table;
  table.path = path;
  bool have_header = false;
  RecordParser parser(text, path);
  while (!parser.done()) {
    if (parser.skip_comment()) continue;
    const bool drop_torn = options.drop_torn_last_line && have_header;
    Record r = parser.next(drop_torn);
    if (r.torn && drop_torn) break;
    if (r.blank()) continue;
    const std::string where = path + ":" + std::to_string(r.line) + ": ";
    if (!have_header) {
      for (const std::string& name : r.fields) {
        if (name.empty()) throw std::runtime_error(where + "empty column name in the header");
        for (const std::string& seen : table.columns)
          if (seen == name) throw std::runtime_error(where + "duplicate column '" + name + "'");
        table.columns.push_back(name);
      }
      have_header = true;
      continue;
    }
    if (r.fields.size() != table.columns.size())
      throw std::runtime_error(where + std::to_string(r.fields.size()) + " fields, the header has " +
                               std::to_string(table.columns.size()));
    table.rows.push_back(std::move(r.fields));
    table.lines.push_back(r.line);
  }
  if (!have_header) throw std::runtime_error(path + ": empty file, no header");
  return table;
}

}  // namespace tumble::io

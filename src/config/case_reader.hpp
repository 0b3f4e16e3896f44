// config/case_reader: a thin layer over toml++ that the case schema
// (case_file.cpp) reads through. It owns the parsed document, applies
// command-line overrides, records which keys the schema consumed and which it
// asked for, and words every user error the same way (SPEC.md section 7):
//   file:line: [section] key = value: what is wrong
//   --set key=value: [section] key: what is wrong       (value from an override)
// Host only: never includes Kokkos (toml++ defeats nvcc's front end).
#pragma once
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/vec3.hpp"

namespace tumble::config {

// The closed/open interval a number must lie in; either end may be absent.
struct Range {
  std::optional<double> lo, hi;
  bool lo_open = false, hi_open = false;

  static Range any() { return {}; }
  static Range at_least(double a) { return {a, std::nullopt, false, false}; }
  static Range above(double a) { return {a, std::nullopt, true, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range half_open(double a, double b) { return {a, b, false, true}; }  // [a, b)
  static Range open(double a, double b) { return {a, b, true, true}; }        // (a, b)

  bool contains(double v) const;
  std::string describe() const;  // "must be >= 0", "must be in [0.01, 1]"
};

std::string format_number(double v);  // shortest text that reads back the same double

class CaseDocument;

// One table of the case as the schema sees it. Every getter marks the key as
// known (for "did you mean" hints) and, when present, as consumed. Getters
// throw InputError with the full location on a wrong type or range.
class Section {
 public:
  Section(CaseDocument& doc, toml::table& table, std::string name);

  const std::string& name() const { return name_; }  // "[simulation]", "[[particle]] #3"
  toml::table& table() const { return *table_; }

  bool has(std::string_view key) const;

  double number(std::string_view key, double fallback, const Range& r = Range::any()) const;
  double required_number(std::string_view key, const Range& r = Range::any()) const;
  std::optional<double> optional_number(std::string_view key, const Range& r = Range::any()) const;
  // A number, or the string `keyword` (e.g. "auto"), which reads as nullopt.
  std::optional<double> number_or_keyword(std::string_view key, std::string_view keyword,
                                          const Range& r = Range::any()) const;

  long long integer(std::string_view key, long long fallback, long long lo, long long hi) const;
  std::optional<long long> optional_integer(std::string_view key, long long lo, long long hi) const;

  bool boolean(std::string_view key, bool fallback) const;

  std::string string(std::string_view key, const std::string& fallback) const;
  std::string required_string(std::string_view key) const;
  std::optional<std::string> optional_string(std::string_view key) const;
  // One of `allowed`; the message lists them.
  std::string choice(std::string_view key, const std::string& fallback,
                     const std::vector<std::string>& allowed) const;

  Vec3 vec3(std::string_view key, Vec3 fallback) const;
  Vec3 required_vec3(std::string_view key) const;

  std::optional<std::vector<double>> numbers(std::string_view key, const Range& each) const;
  std::optional<std::vector<long long>> integers(std::string_view key, long long lo, long long hi) const;
  std::optional<std::vector<std::string>> strings(std::string_view key) const;

  // Sub-table [name.key]; nullopt when absent.
  std::optional<Section> table(std::string_view key) const;
  // Array of tables [[key]] (top level: name "[[key]] #i", i from 0).
  std::vector<Section> tables(std::string_view key) const;

  // "file:line: [section] key" for a present key, "file:line: [section]"
  // (the table's line) for an absent one.
  std::string where(std::string_view key) const;
  std::string where() const;
  std::string location_of(std::string_view key) const;  // "file:line" of the key, or of the table
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;  // adds " = value" when present
  [[noreturn]] void fail(const std::string& what) const;                        // about the table itself

  // If an unread key of this table looks like a misspelling of `wanted`,
  // throws the unknown-key error for it; call before reporting that
  // `wanted` (a key or a table) is missing, so a typo is named as such.
  void blame_near_miss(std::string_view wanted) const;

  // Marks a key as read without reading it (a key the schema refuses with
  // its own message, or one only another reader interprets).
  void touch(std::string_view key) const;

 private:
  toml::node* find(std::string_view key) const;  // marks known + consumed
  toml::node& require(std::string_view key, const std::string& expected) const;
  [[noreturn]] void wrong_type(std::string_view key, const toml::node& n, const std::string& expected) const;
  double checked_number(std::string_view key, const toml::node& n, const Range& r) const;
  long long checked_integer(std::string_view key, const toml::node& n, long long lo, long long hi) const;

  CaseDocument* doc_;
  toml::table* table_;
  std::string name_;
};

// A parsed case file plus the bookkeeping for errors. Not copyable or
// movable: Sections and the bookkeeping hold pointers into it.
class CaseDocument {
 public:
  // Reads the file; throws "path: missing file" or the TOML syntax error
  // with its line and column.
  static std::string read_text(const std::string& path);
  CaseDocument(const std::string& text, const std::string& name);
  CaseDocument(const CaseDocument&) = delete;
  CaseDocument& operator=(const CaseDocument&) = delete;

  const std::string& name() const { return name_; }

  // Applies `dotted.key=value` overrides in order. The value is read as a
  // TOML value, else as a bare string. Array elements are addressed by index
  // from 0: particle.2.radius or particle[2].radius. The key is checked
  // against the schema later, like a key of the file.
  void apply_overrides(const std::vector<std::string>& overrides);

  Section root();

  // After the schema has read everything: throws for the first key or table
  // (in file order, overrides last) that no getter consumed.
  void check_all_consumed() const;

  // The document as toml++ prints it: the resolved case after overrides.
  std::string canonical_text() const;

  // "file:line", "file" (no line known) or "--set k=v" for a node.
  std::string location(const toml::node& n) const;
  std::string location(const toml::key& k) const;

 private:
  friend class Section;
  void apply_override(const std::string& text);
  void mark_known(const toml::table& t, std::string_view key) { known_[&t].insert(std::string(key)); }
  void mark_consumed(const toml::node& n) { consumed_.insert(&n); }
  void name_table(const toml::table& t, const std::string& name) { table_names_[&t] = name; }
  // Throws the unknown-key error for `key` of `t` if its spelling is close to
  // `wanted`; used when a required key is missing, so a typo is named as such.
  void blame_near_miss(const toml::table& t, std::string_view wanted) const;
  [[noreturn]] void unknown_key(const toml::table& parent, const toml::key& k, const toml::node& n) const;

  std::string name_;
  toml::table root_;
  std::set<const toml::node*> consumed_;
  std::map<const toml::table*, std::set<std::string>> known_;
  std::map<const toml::table*, std::string> table_names_;
};

// Levenshtein-closest candidate within a small distance, or empty.
std::string closest_spelling(std::string_view word, const std::set<std::string>& candidates);

}  // namespace tumble::config

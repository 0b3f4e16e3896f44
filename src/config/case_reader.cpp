#include "config/case_reader.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "config/toml_text.hpp"
#include "core/error.hpp"

namespace tumble::config {
namespace {

// "a string", "an integer", ...: the words of the type errors.
std::string type_phrase(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

// The value as a case file would spell it, kept to one short line.
std::string value_text(const toml::node& n) {
  if (n.is_table()) return "{...}";
  std::string s = toml_value(n);
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

bool is_override(const toml::source_region& s) { return s.path && s.path->rfind("--set ", 0) == 0; }

}  // namespace

// ---------------------------------------------------------------- Range

bool Range::contains(double v) const {
  if (lo && (lo_open ? !(v > *lo) : !(v >= *lo))) return false;
  if (hi && (hi_open ? !(v < *hi) : !(v <= *hi))) return false;
  return true;
}

std::string Range::describe() const {
  if (lo && hi)
    return std::string("must be in ") + (lo_open ? "(" : "[") + format_number(*lo) + ", " +
           format_number(*hi) + (hi_open ? ")" : "]");
  if (lo) return std::string("must be ") + (lo_open ? "> " : ">= ") + format_number(*lo);
  if (hi) return std::string("must be ") + (hi_open ? "< " : "<= ") + format_number(*hi);
  return "must be a finite number";
}

std::string format_number(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// ---------------------------------------------------------------- CaseDocument

std::string CaseDocument::read_text(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": missing file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, not a case file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading");
  std::ostringstream os;
  os << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return os.str();
}

CaseDocument::CaseDocument(const std::string& text, const std::string& name) : name_(name) {
  try {
    root_ = toml::parse(text, name_);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(name_ + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                     ": TOML syntax error: " + std::string(e.description()));
  }
  name_table(root_, "the top level");
}

Section CaseDocument::root() { return Section(*this, root_, ""); }

std::string CaseDocument::canonical_text() const {
  return toml_document(root_);
}

std::string CaseDocument::location(const toml::node& n) const {
  const auto& s = n.source();
  if (is_override(s)) return *s.path;
  if (s.begin.line > 0) return name_ + ":" + std::to_string(s.begin.line);
  // Implicit tables ([contact] above [contact.particle_particle]) have no
  // source of their own: use their first located member.
  if (const toml::table* t = n.as_table()) {
    std::string best;
    unsigned best_line = 0;
    for (auto&& [k, v] : *t) {
      const auto& vs = v.source();
      if (is_override(vs)) {
        if (best.empty()) best = *vs.path;
      } else if (vs.begin.line > 0 && (best_line == 0 || vs.begin.line < best_line)) {
        best_line = vs.begin.line;
      }
    }
    if (best_line > 0) return name_ + ":" + std::to_string(best_line);
    if (!best.empty()) return best;
  }
  if (const toml::array* a = n.as_array(); a && !a->empty()) return location(*a->get(0));
  return name_;
}

std::string CaseDocument::location(const toml::key& k) const {
  const auto& s = k.source();
  if (is_override(s)) return *s.path;
  if (s.begin.line > 0) return name_ + ":" + std::to_string(s.begin.line);
  return name_;
}

// ---------------------------------------------------------------- Section

Section::Section(CaseDocument& doc, toml::table& table, std::string name)
    : doc_(&doc), table_(&table), name_(std::move(name)) {
  doc_->mark_consumed(table);
  if (!name_.empty()) doc_->name_table(table, name_);
}

toml::node* Section::find(std::string_view key) const {
  doc_->mark_known(*table_, key);
  toml::node* n = table_->get(key);
  if (n) doc_->mark_consumed(*n);
  return n;
}

void Section::touch(std::string_view key) const { find(key); }

void Section::blame_near_miss(std::string_view wanted) const {
  doc_->mark_known(*table_, wanted);
  doc_->blame_near_miss(*table_, wanted);
}

bool Section::has(std::string_view key) const {
  doc_->mark_known(*table_, key);
  return table_->contains(key);
}

std::string Section::where() const {
  const std::string loc = doc_->location(*table_);
  return name_.empty() ? loc : loc + ": " + name_;
}

std::string Section::location_of(std::string_view key) const {
  const toml::node* n = table_->get(key);
  return n ? doc_->location(*n) : doc_->location(*table_);
}

std::string Section::where(std::string_view key) const {
  return location_of(key) + ": " + (name_.empty() ? "" : name_ + " ") + std::string(key);
}

void Section::fail(std::string_view key, const std::string& what) const {
  const toml::node* n = table_->get(key);
  std::string msg = where(key);
  if (n && !n->is_table()) msg += " = " + value_text(*n);
  throw InputError(msg + ": " + what);
}

void Section::fail(const std::string& what) const { throw InputError(where() + ": " + what); }

void Section::wrong_type(std::string_view key, const toml::node& n, const std::string& expected) const {
  std::string got = type_phrase(n);
  if (!n.is_table() && !n.is_array()) got += " (" + value_text(n) + ")";
  throw InputError(where(key) + ": expected " + expected + ", got " + got);
}

toml::node& Section::require(std::string_view key, const std::string& expected) const {
  toml::node* n = find(key);
  if (!n) {
    doc_->blame_near_miss(*table_, key);
    throw InputError(where() + ": missing key '" + std::string(key) + "' (" + expected + ")");
  }
  return *n;
}

double Section::checked_number(std::string_view key, const toml::node& n, const Range& r) const {
  // Integers are accepted where floats are expected (radius = 1).
  double v = 0.0;
  if (const auto* i = n.as_integer())
    v = static_cast<double>(i->get());
  else if (const auto* f = n.as_floating_point())
    v = f->get();
  else
    wrong_type(key, n, "a number");
  if (!std::isfinite(v)) fail(key, r.lo || r.hi ? "must be a finite number " + r.describe().substr(8)
                                                : "must be a finite number");
  if (!r.contains(v)) fail(key, r.describe());
  return v;
}

double Section::number(std::string_view key, double fallback, const Range& r) const {
  const toml::node* n = find(key);
  return n ? checked_number(key, *n, r) : fallback;
}

double Section::required_number(std::string_view key, const Range& r) const {
  const std::string want = r.lo || r.hi ? "a number that " + r.describe() : std::string("a number");
  return checked_number(key, require(key, want), r);
}

std::optional<double> Section::optional_number(std::string_view key, const Range& r) const {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  return checked_number(key, *n, r);
}

std::optional<double> Section::number_or_keyword(std::string_view key, std::string_view keyword,
                                                 const Range& r) const {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  if (const auto* s = n->as_string()) {
    if (s->get() == keyword) return std::nullopt;
    fail(key, "expected a number or \"" + std::string(keyword) + "\"");
  }
  if (!n->is_number()) wrong_type(key, *n, "a number or \"" + std::string(keyword) + "\"");
  return checked_number(key, *n, r);
}

long long Section::checked_integer(std::string_view key, const toml::node& n, long long lo, long long hi) const {
  const auto* i = n.as_integer();
  if (!i) wrong_type(key, n, "an integer");
  const long long v = i->get();
  if (v < lo || v > hi) {
    if (hi == std::numeric_limits<long long>::max())
      fail(key, "must be >= " + std::to_string(lo));
    fail(key, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

long long Section::integer(std::string_view key, long long fallback, long long lo, long long hi) const {
  const toml::node* n = find(key);
  return n ? checked_integer(key, *n, lo, hi) : fallback;
}

std::optional<long long> Section::optional_integer(std::string_view key, long long lo, long long hi) const {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  return checked_integer(key, *n, lo, hi);
}

bool Section::boolean(std::string_view key, bool fallback) const {
  const toml::node* n = find(key);
  if (!n) return fallback;
  const auto* b = n->as_boolean();
  if (!b) wrong_type(key, *n, "true or false");
  return b->get();
}

std::optional<std::string> Section::optional_string(std::string_view key) const {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  const auto* s = n->as_string();
  if (!s) wrong_type(key, *n, "a string");
  if (s->get().empty()) fail(key, "must not be empty");
  return s->get();
}

std::string Section::string(std::string_view key, const std::string& fallback) const {
  return optional_string(key).value_or(fallback);
}

std::string Section::required_string(std::string_view key) const {
  require(key, "a string");
  return *optional_string(key);
}

std::string Section::choice(std::string_view key, const std::string& fallback,
                            const std::vector<std::string>& allowed) const {
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  const toml::node* n = find(key);
  if (!n) return fallback;
  const auto* s = n->as_string();
  if (!s) wrong_type(key, *n, "one of " + list);
  for (const auto& a : allowed)
    if (s->get() == a) return a;
  fail(key, "must be one of " + list);
}

namespace {
const toml::array* as_number_array(const toml::node& n) {
  const toml::array* a = n.as_array();
  if (!a) return nullptr;
  for (const auto& e : *a)
    if (!e.is_number()) return nullptr;
  return a;
}
}  // namespace

Vec3 Section::vec3(std::string_view key, Vec3 fallback) const {
  if (!has(key)) {
    find(key);
    return fallback;
  }
  return required_vec3(key);
}

Vec3 Section::required_vec3(std::string_view key) const {
  const toml::node& n = require(key, "3 numbers [x, y, z]");
  const toml::array* a = as_number_array(n);
  if (!a || a->size() != 3) {
    if (a) fail(key, "expected 3 numbers [x, y, z], got " + std::to_string(a->size()));
    if (const toml::array* b = n.as_array()) {
      for (const auto& e : *b)
        if (!e.is_number()) fail(key, "expected 3 numbers [x, y, z], got an element that is " + type_phrase(e));
    }
    wrong_type(key, n, "3 numbers [x, y, z]");
  }
  double c[3];
  for (int i = 0; i < 3; ++i) {
    const toml::node& e = *a->get(static_cast<std::size_t>(i));
    c[i] = e.is_integer() ? static_cast<double>(e.as_integer()->get()) : e.as_floating_point()->get();
    if (!std::isfinite(c[i])) fail(key, "components must be finite numbers");
  }
  return {c[0], c[1], c[2]};
}

std::optional<std::vector<double>> Section::numbers(std::string_view key, const Range& each) const {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a) wrong_type(key, *n, "an array of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    const std::string entry = "entry " + std::to_string(i) + " ";
    if (!e.is_number()) fail(key, entry + "is " + type_phrase(e) + ", expected a number");
    const double v = e.is_integer() ? static_cast<double>(e.as_integer()->get()) : e.as_floating_point()->get();
    if (!std::isfinite(v) || !each.contains(v))
      fail(key, entry + "(" + format_number(v) + ") " + each.describe());
    out.push_back(v);
  }
  return out;
}

std::optional<std::vector<long long>> Section::integers(std::string_view key, long long lo, long long hi) const {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a) wrong_type(key, *n, "an array of integers");
  std::vector<long long> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    const std::string entry = "entry " + std::to_string(i) + " ";
    if (!e.is_integer()) fail(key, entry + "is " + type_phrase(e) + ", expected an integer");
    const long long v = e.as_integer()->get();
    if (v < lo || v > hi)
      fail(key, entry + "(" + std::to_string(v) + ") must be in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
    out.push_back(v);
  }
  return out;
}

std::optional<Section> Section::table(std::string_view key) const {
  toml::node* n = find(key);
  if (!n) return std::nullopt;
  const std::string full = name_.empty() ? std::string(key) : name_.substr(1, name_.size() - 2) + "." + std::string(key);
  toml::table* t = n->as_table();
  if (!t) {
    if (n->is_array_of_tables())
      throw InputError(doc_->location(*n) + ": [[" + full + "]] must be a single table [" + full +
                       "], not an array of tables");
    wrong_type(key, *n, "a table [" + full + "]");
  }
  return Section(*doc_, *t, "[" + full + "]");
}

std::vector<Section> Section::tables(std::string_view key) const {
  toml::node* n = find(key);
  std::vector<Section> out;
  if (!n) return out;
  const std::string k(key);
  if (n->is_table())
    throw InputError(doc_->location(*n) + ": [" + k + "] must be written [[" + k +
                     "]]: one [[" + k + "]] table per entry");
  toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables())
    throw InputError(doc_->location(*n) + ": '" + k + "' must be [[" + k + "]] tables, got " + type_phrase(*n));
  // Nested arrays ([[contact.pair]]) are named by their full path.
  const std::string full = name_.empty() ? k : name_.substr(1, name_.size() - 2) + "." + k;
  for (std::size_t i = 0; i < a->size(); ++i)
    out.emplace_back(*doc_, *a->get(i)->as_table(), "[[" + full + "]] #" + std::to_string(i));
  return out;
}

std::optional<std::vector<std::string>> Section::strings(std::string_view key) const {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a) wrong_type(key, *n, "an array of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    if (!e.is_string()) fail(key, "entry " + std::to_string(i) + " is " + type_phrase(e) + ", expected a string");
    out.push_back(e.as_string()->get());
  }
  return out;
}

}  // namespace tumble::config

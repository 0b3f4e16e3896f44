// Command-line overrides (--set dotted.key=value). Each value is parsed as a
// one-line TOML document whose source path is the override itself, so every
// node it creates (array elements included) reports "--set k=v" as its
// location instead of a file line.
#include <cctype>

#include "config/case_reader.hpp"
#include "config/toml_text.hpp"
#include "core/error.hpp"

namespace tumble::config {
namespace {

std::string trim(std::string s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

// particle[2].radius -> particle.2.radius, then split on dots.
std::vector<std::string> key_path(const std::string& key, const std::string& origin) {
  std::string k;
  for (char c : key) {
    if (c == '[') k += '.';
    else if (c != ']') k += c;
  }
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = k.find('.', start);
    parts.push_back(trim(k.substr(start, dot == std::string::npos ? std::string::npos : dot - start)));
    if (parts.back().empty()) throw InputError(origin + ": empty part in the key '" + key + "'");
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

bool is_index(const std::string& s) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// The value as a TOML value if it is one ("1e-5", "[0, 0, -1.62]", "true"),
// else as a bare string ("atomic" without quotes).
toml::table parse_value(const std::string& value, const std::string& origin) {
  try {
    toml::table t = toml::parse("v = " + value, origin);
    if (t.size() == 1 && t.contains("v")) return t;
  } catch (const toml::parse_error&) {
  }
  try {
    return toml::parse("v = " + toml_quoted(value), origin);
  } catch (const toml::parse_error& e) {
    throw InputError(origin + ": the value is neither TOML nor a plain string (" + std::string(e.description()) + ")");
  }
}

std::string joined(const std::vector<std::string>& parts, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += (i ? "." : "") + parts[i];
  return s;
}

}  // namespace

void CaseDocument::apply_overrides(const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) apply_override(o);
}

void CaseDocument::apply_override(const std::string& text) {
  const std::string origin = "--set " + text;
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw InputError(origin + ": expected key=value, e.g. --set simulation.time_step=1e-5");
  const std::string key = trim(text.substr(0, eq));
  if (key.empty()) throw InputError(origin + ": the key before '=' is empty");
  const std::vector<std::string> parts = key_path(key, origin);
  toml::table parsed = parse_value(trim(text.substr(eq + 1)), origin);
  toml::node& value = *parsed.get("v");

  // Walk to the parent, creating missing tables: the schema check afterwards
  // reports a created key that it does not know, like a typo in the file.
  toml::node* cur = &root_;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& p = parts[i];
    if (toml::table* t = cur->as_table()) {
      toml::node* next = t->get(p);
      if (!next) {
        t->insert(p, toml::table{});
        next = t->get(p);
      }
      cur = next;
    } else if (toml::array* a = cur->as_array()) {
      if (!is_index(p) || std::stoul(p) >= a->size())
        throw InputError(origin + ": '" + joined(parts, i) + "' has " + std::to_string(a->size()) +
                         " entries (indices from 0), no entry '" + p + "'");
      cur = a->get(std::stoul(p));
    } else {
      throw InputError(origin + ": '" + joined(parts, i) + "' is a single value, it has no member '" + p + "'");
    }
  }
  const std::string& last = parts.back();
  if (toml::table* t = cur->as_table()) {
    // [fill] count and fill_fraction are two ways to say one thing: setting
    // one on the command line replaces the file's other.
    if (parts.size() == 2 && parts[0] == "fill" && (last == "count" || last == "fill_fraction"))
      t->erase(last == "count" ? "fill_fraction" : "count");
    value.visit([&](auto& v) { t->insert_or_assign(last, std::move(v)); });
  } else if (toml::array* a = cur->as_array()) {
    if (!is_index(last) || std::stoul(last) >= a->size())
      throw InputError(origin + ": '" + joined(parts, parts.size() - 1) + "' has " + std::to_string(a->size()) +
                       " entries (indices from 0), no entry '" + last + "'");
    value.visit([&](auto& v) { a->replace(a->cbegin() + static_cast<long>(std::stoul(last)), std::move(v)); });
  } else {
    throw InputError(origin + ": '" + joined(parts, parts.size() - 1) + "' is a single value, it has no member '" +
                     last + "'");
  }
}

}  // namespace tumble::config

#include "config/toml_text.hpp"

#include <sstream>

#include "config/case_reader.hpp"

namespace tumble::config {
namespace {

bool bare_key(const std::string& k) {
  if (k.empty()) return false;
  for (char c : k)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

std::string key_text(const std::string& k) { return bare_key(k) ? k : toml_quoted(k); }

std::string float_text(double v) {
  std::string s = format_number(v);
  // "1" would read back as an integer: keep the float a float.
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

bool is_header_kind(const toml::node& n) { return n.is_table() || n.is_array_of_tables(); }

void emit_table(std::ostringstream& os, const toml::table& t, const std::string& path, bool header) {
  bool has_values = false;
  for (auto&& [k, v] : t)
    if (!is_header_kind(v)) has_values = true;
  if (header && (has_values || t.empty())) os << "\n[" << path << "]\n";
  for (auto&& [k, v] : t)
    if (!is_header_kind(v)) os << key_text(std::string(k.str())) << " = " << toml_value(v) << "\n";
  for (auto&& [k, v] : t) {
    const std::string sub = (path.empty() ? "" : path + ".") + key_text(std::string(k.str()));
    if (const toml::table* st = v.as_table()) {
      emit_table(os, *st, sub, true);
    } else if (v.is_array_of_tables()) {
      for (const auto& e : *v.as_array()) {
        os << "\n[[" << sub << "]]\n";
        emit_table(os, *e.as_table(), sub, false);
      }
    }
  }
}

}  // namespace

std::string toml_quoted(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out = "\"";
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      out += "\\u00";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string toml_value(const toml::node& n) {
  if (const auto* s = n.as_string()) return toml_quoted(s->get());
  if (const auto* i = n.as_integer()) return std::to_string(i->get());
  if (const auto* f = n.as_floating_point()) return float_text(f->get());
  if (const auto* b = n.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + toml_value(*a->get(i));
    return out + "]";
  }
  if (const auto* t = n.as_table()) {
    std::string out = "{";
    bool first = true;
    for (auto&& [k, v] : *t) {
      out += std::string(first ? " " : ", ") + key_text(std::string(k.str())) + " = " + toml_value(v);
      first = false;
    }
    return out + (first ? "}" : " }");
  }
  std::ostringstream os;  // dates and times: toml++'s own spelling is exact
  n.visit([&](const auto& x) { os << x; });
  return os.str();
}

std::string toml_document(const toml::table& root) {
  std::ostringstream os;
  emit_table(os, root, "", false);
  std::string s = os.str();
  if (!s.empty() && s[0] == '\n') s.erase(0, 1);
  return s;
}

}  // namespace tumble::config

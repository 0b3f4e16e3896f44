// Unknown keys and tables: after the schema has read a case, anything it did
// not consume is a mistake (usually a typo) and is reported with its line and
// the nearest known spelling, never ignored.
#include <algorithm>
#include <cctype>

#include "config/case_reader.hpp"
#include "core/error.hpp"

namespace tumble::config {
namespace {

std::string folded(std::string_view s) {
  std::string out;
  for (char c : s) out += c == '-' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

bool is_override(const toml::source_region& s) { return s.path && s.path->rfind("--set ", 0) == 0; }

struct Stray {
  bool from_override;
  unsigned line;
  const toml::table* parent;
  const toml::key* key;
  const toml::node* node;
};

}  // namespace

std::string closest_spelling(std::string_view word, const std::set<std::string>& candidates) {
  const std::string w = folded(word);
  const std::size_t limit = w.size() <= 3 ? 1 : w.size() <= 7 ? 2 : 3;
  std::string best;
  std::size_t best_d = limit + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(w, folded(c));
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

void CaseDocument::unknown_key(const toml::table& parent, const toml::key& k, const toml::node& n) const {
  const std::string loc = is_override(n.source()) || k.source().begin.line == 0 ? location(n) : location(k);
  const bool top = &parent == &root_;
  const std::string pname = table_names_.count(&parent) ? table_names_.at(&parent) : "?";
  const std::set<std::string> none;
  const auto known_it = known_.find(&parent);
  const std::set<std::string>& known = known_it == known_.end() ? none : known_it->second;
  const std::string key(k.str());

  if (known.count(key))  // asked for but left unread: the schema skips it in this kind of case
    throw InputError(loc + ": " + (top ? "[" + key + "]" : pname + " " + key) + " has no effect in this case");

  std::string what;
  if (top)
    what = n.is_array_of_tables() ? "unknown table [[" + key + "]]"
           : n.is_table()         ? "unknown table [" + key + "]"
                                  : "unknown key '" + key + "' at the top level (keys belong in a [section])";
  else if (n.is_table() && pname.size() > 2 && pname[0] == '[' && pname[1] != '[')
    what = "unknown table [" + pname.substr(1, pname.size() - 2) + "." + key + "]";
  else
    what = "unknown key '" + key + "' in " + pname;

  const std::string near = closest_spelling(key, known);
  if (!near.empty()) {
    what += " (did you mean '" + near + "'?)";
  } else if (!known.empty()) {
    std::string list;
    for (const auto& c : known) list += (list.empty() ? "" : ", ") + (top ? "[" + c + "]" : c);
    what += " (known here: " + list + ")";
  }
  throw InputError(loc + ": " + what);
}

void CaseDocument::blame_near_miss(const toml::table& t, std::string_view wanted) const {
  for (auto&& [k, v] : t)
    if (!consumed_.count(&v) && !closest_spelling(k.str(), {std::string(wanted)}).empty()) unknown_key(t, k, v);
}

void CaseDocument::check_all_consumed() const {
  std::vector<Stray> strays;
  // Depth-first over what the schema read; whatever it did not read is stray.
  auto visit = [&](const toml::table& t, auto&& self) -> void {
    for (auto&& [k, v] : t) {
      if (!consumed_.count(&v)) {
        const bool ov = is_override(v.source());
        const unsigned line = k.source().begin.line ? k.source().begin.line : v.source().begin.line;
        strays.push_back({ov, line, &t, &k, &v});
      } else if (const toml::table* sub = v.as_table()) {
        self(*sub, self);
      } else if (const toml::array* a = v.as_array()) {
        for (const auto& e : *a)
          if (const toml::table* et = e.as_table(); et && consumed_.count(et)) self(*et, self);
      }
    }
  };
  visit(root_, visit);
  if (strays.empty()) return;
  const auto first = std::min_element(strays.begin(), strays.end(), [](const Stray& a, const Stray& b) {
    if (a.from_override != b.from_override) return !a.from_override;
    return a.line < b.line;
  });
  unknown_key(*first->parent, *first->key, *first->node);
}

}  // namespace tumble::config

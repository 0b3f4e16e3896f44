// config/case_diff: the line-by-line comparison of two resolved case texts
// (see case_diff.hpp). The resolved text has one "key = value" per line under
// its table header, which is what makes a comparison by lines exact.
#include "config/case_diff.hpp"

#include <sstream>

namespace tumble::config {

std::map<std::string, std::string> physics_entries(const std::string& case_text) {
  std::istringstream in(case_text);
  std::map<std::string, std::string> entries;
  std::string table;
  int array_index = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    if (line[0] == '[') {
      table = line;
      if (line.rfind("[[", 0) == 0) table += " #" + std::to_string(array_index++);
      continue;
    }
    const std::string key = line.substr(0, line.find(" = "));
    if (key != "cache_dir") entries[table + " " + key] = line;
  }
  return entries;
}

namespace {

// "[table] key = value": the table without its array position, then the line.
std::string located(const std::string& entry_key, const std::string& line) {
  return entry_key.substr(0, entry_key.find(' ')) + " " + line;
}

std::string value_of(const std::string& line) { return line.substr(line.find(" = ") + 3); }

}  // namespace

std::string case_differences(const std::string& saved, const std::string& now) {
  const auto before = physics_entries(saved), after = physics_entries(now);
  std::string out;
  auto add = [&](const std::string& text) { out += (out.empty() ? "" : "; ") + text; };
  for (const auto& [key, line] : after) {
    const auto it = before.find(key);
    if (it == before.end()) add(located(key, line) + " (not in the run's case)");
    else if (it->second != line) add(located(key, line) + " (was " + value_of(it->second) + ")");
  }
  for (const auto& [key, line] : before)
    if (!after.count(key)) add(located(key, line) + " (missing now)");
  return out;
}

}  // namespace tumble::config

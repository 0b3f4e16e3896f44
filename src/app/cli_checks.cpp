// app/cli_checks: see the header.
#include "app/cli_checks.hpp"

#include <cmath>
#include <set>
#include <string>
#include <thread>

#include "config/case_reader.hpp"

namespace tumble::app {
namespace {

// The value as a finite number, or an error text naming it.
bool parse_number(const std::string& text, double& value, std::string& error) {
  std::size_t used = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || used == 0 || !std::isfinite(value)) {
    error = "'" + text + "' is not a number";
    return false;
  }
  return true;
}

}  // namespace

// A validator that parses the value as a number and accepts it when `ok`
// holds; otherwise "<value> <fails>".
template <class Ok>
CLI::Validator number_check(Ok ok, const char* fails, const char* description) {
  return CLI::Validator(
      [ok, fails](std::string& text) {
        double v;
        std::string error;
        if (!parse_number(text, v, error)) return error;
        return ok(v) ? std::string() : text + " " + fails;
      },
      description);
}

CLI::Validator positive_number() {
  return number_check([](double v) { return v > 0; }, "is not a positive number", "POSITIVE");
}

CLI::Validator non_negative_number() {
  return number_check([](double v) { return v >= 0; }, "is negative", "NON-NEGATIVE");
}

CLI::Validator thread_count() {
  return CLI::Validator(
      [](std::string& text) {
        double v;
        std::string error;
        if (!parse_number(text, v, error)) return error;
        const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
        if (v < 1 || v != std::floor(v)) return text + " is not a whole number of at least 1";
        if (v > hardware)
          return text + ": this machine runs " + std::to_string(hardware) + " hardware threads; give at most " +
                 std::to_string(hardware);
        return std::string();
      },
      "1..HARDWARE-THREADS");
}

std::string subcommand_problem(const CLI::App& app, int argc, const char* const* argv) {
  std::set<std::string> names;
  std::string list;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    names.insert(sub->get_name());
    list += (list.empty() ? "" : ", ") + sub->get_name();
  }
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--backend" || a == "--threads") {
      ++i;  // its value
      continue;
    }
    if (!a.empty() && a[0] == '-') continue;
    if (names.count(a)) return "";  // a known subcommand: the error is another one
    const std::string near = config::closest_spelling(a, names);
    return "unknown subcommand '" + a + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
           "; the subcommands: " + list + " (tumble --help)";
  }
  return "no subcommand given; the subcommands: " + list + " (tumble --help)";
}

}  // namespace tumble::app

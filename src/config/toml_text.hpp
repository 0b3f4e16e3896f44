// config/toml_text: TOML text for a toml++ tree that a person can read:
// floats in the shortest form that reads back to the same double (toml++
// prints 17 digits, 0.29999999999999999), strings in double quotes. Used for
// the canonical case text saved into run directories and for values quoted
// in error messages.
#pragma once
#include <string>

#include <toml++/toml.h>

namespace tumble::config {

// The whole document: values of a table before its sub-tables, keys in
// toml++'s (sorted) order. Reads back to an equal tree.
std::string toml_document(const toml::table& root);

// One value as it would appear after "key = " (tables inline).
std::string toml_value(const toml::node& n);

// A TOML basic string holding s verbatim.
std::string toml_quoted(const std::string& s);

}  // namespace tumble::config

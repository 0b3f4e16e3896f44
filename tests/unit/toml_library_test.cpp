// The TOML library as this program links it (Debian's libtomlplusplus 3.3)
// on every character its whitespace test mishandles. In toml++ 3.3.0,
// is_non_ascii_horizontal_whitespace reaches TOML_UNREACHABLE
// (__builtin_unreachable) for most code points from U+00A1 to U+FEFE: the
// library's own undefined behaviour, found by scripts/run-fuzz when toml++
// was compiled from its headers with UBSan. The parser asks that question
// wherever whitespace may stand (between tokens, after a value, after a
// line-ending backslash in a multi-line string). These checks put every such
// code point in each of those places and demand what TOML 1.0 says: none of
// them is whitespace, so outside a string it is a syntax error (an exception,
// never a crash or an accepted file) and inside a string it is kept.
#include <catch2/catch.hpp>

#include <string>
#include <string_view>
#include <vector>
#include <utility>

#include <toml++/toml.h>

namespace {

// UTF-8 for one code point (no surrogates are passed).
std::string utf8(char32_t c) {
  std::string s;
  if (c < 0x80) {
    s += static_cast<char>(c);
  } else if (c < 0x800) {
    s += static_cast<char>(0xC0 | (c >> 6));
    s += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    s += static_cast<char>(0xE0 | (c >> 12));
    s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | (c >> 18));
    s += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    s += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (c & 0x3F));
  }
  return s;
}

bool parses(const std::string& text) {
  try {
    (void)toml::parse(text, std::string_view{"t.toml"});
    return true;
  } catch (const toml::parse_error&) {
    return false;
  }
}

bool is_surrogate(char32_t c) { return c >= 0xD800 && c <= 0xDFFF; }

// TOML 1.0 whitespace is tab and space only. toml++ also takes the Unicode
// horizontal spaces (U+00A0, U+1680, U+2000..U+200B, U+202F, U+205F,
// U+2060, U+3000, U+FEFF) as whitespace by design; those are not the
// mishandled ones and are left out.
bool toml_plus_plus_whitespace(char32_t c) {
  return c == 0xA0 || c == 0x1680 || c == 0x180E || (c >= 0x2000 && c <= 0x200B) || c == 0x202F ||
         (c >= 0x205F && c <= 0x2060) || c == 0x3000 || c == 0xFEFF;
}

// Every code point of the mishandled range, with its UTF-8.
std::vector<std::pair<char32_t, std::string>> affected_characters() {
  std::vector<std::pair<char32_t, std::string>> out;
  for (char32_t c = 0xA1; c <= 0xFEFE; ++c)
    if (!is_surrogate(c) && !toml_plus_plus_whitespace(c)) out.emplace_back(c, utf8(c));
  return out;
}

}  // namespace

TEST_CASE("the linked toml++ refuses every non-ASCII character between tokens", "[unit][config]") {
  int refused = 0, tried = 0;
  for (const auto& [c, ch] : affected_characters()) {
    ++tried;
    const bool after_value = parses("a = 1" + ch + "\n");
    const bool before_key = parses(ch + "a = 1\n");
    const bool before_equals = parses("a " + ch + "= 1\n");
    const bool in_array = parses("a = [1," + ch + "2]\n");
    const bool after_header = parses("[t]" + ch + "\n");
    if (after_value || before_key || before_equals || in_array || after_header) {
      FAIL_CHECK("U+" << std::hex << static_cast<unsigned>(c) << " accepted as whitespace");
    } else {
      ++refused;
    }
  }
  CHECK(refused == tried);
}

TEST_CASE("the linked toml++ keeps every non-ASCII character inside strings and comments", "[unit][config]") {
  int kept = 0, tried = 0;
  for (const auto& [c, ch] : affected_characters()) {
    ++tried;
    bool ok = true;
    try {
      // A line-ending backslash trims the whitespace that follows; the
      // character ends the trimming and stays.
      const toml::table t = toml::parse("a = \"\"\"x\\\n  " + ch + "y\"\"\"\nb = \"" + ch + "\" # " + ch + "\n",
                                        std::string_view{"t.toml"});
      ok = t["a"].value<std::string>() == "x" + ch + "y" && t["b"].value<std::string>() == ch;
    } catch (const toml::parse_error&) {
      ok = false;
    }
    if (ok) {
      ++kept;
    } else {
      FAIL_CHECK("U+" << std::hex << static_cast<unsigned>(c) << " lost or refused inside a string");
    }
  }
  CHECK(kept == tried);
}

// Every case file shipped in cases/ and its sub-folders (found at test time,
// so a new file is covered without editing this test) reads without error,
// the explicit ones build a model, and each has its entry in
// cases/README.md (CONTRIBUTING.md "How to add a case", steps 1-2).
#include "tumble/source_paths.hpp"
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "config/case_file.hpp"
#include "config/model_builder.hpp"

using namespace tumble;
using namespace tumble::config;

TEST_CASE("every case file in cases/ reads, explicit ones build, and cases/README.md describes each", "[unit]") {
  const std::filesystem::path dir = std::filesystem::path(TUMBLE_SOURCE_DIR) / "cases";
  std::ifstream readme_in(dir / "README.md");
  REQUIRE(readme_in);
  const std::string readme((std::istreambuf_iterator<char>(readme_in)), std::istreambuf_iterator<char>());
  int blender = 0, explicit_cases = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".toml") continue;
    const std::string relative = std::filesystem::relative(entry.path(), dir).generic_string();
    // cases/study/ holds the study's definition (scripts/run-study reads it;
    // cli_study_tiny runs it), not a case.
    if (relative.rfind("study/", 0) == 0) continue;
    INFO(relative);
    CaseConfig c;
    REQUIRE_NOTHROW(c = read_case(entry.path().string()));
    if (c.is_blender()) {
      ++blender;
    } else {
      Model m;
      REQUIRE_NOTHROW(m = build_explicit_model(c));
      CHECK(m.dt > 0.0);
      CHECK(!m.particles.empty());
      ++explicit_cases;
    }
    // README.md gives each case a heading "## `<path under cases/>`...".
    CHECK(readme.find("## `" + relative + "`") != std::string::npos);
  }
  // The glob must have found the files shipped today (3 blender cases, 2
  // explicit examples), or it proves nothing.
  CHECK(blender >= 3);
  CHECK(explicit_cases >= 2);
}

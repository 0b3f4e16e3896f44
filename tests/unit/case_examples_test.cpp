// Every example case shipped in cases/examples reads without error, and the
// explicit ones build a model (so the documentation's examples stay true).
#include "tumble/source_paths.hpp"
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "config/case_file.hpp"
#include "config/model_builder.hpp"

using namespace tumble;
using namespace tumble::config;

TEST_CASE("the example cases read and the explicit ones build", "[config][unit]") {
  const std::filesystem::path dir = std::filesystem::path(TUMBLE_SOURCE_DIR) / "cases" / "examples";
  int explicit_cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    INFO(entry.path().string());
    const CaseConfig c = read_case(entry.path().string());
    if (!c.is_blender()) {
      const Model m = build_explicit_model(c);
      CHECK(m.dt > 0.0);
      ++explicit_cases;
    }
  }
  CHECK(explicit_cases >= 2);  // two-sphere impact, sphere on plane
}

TEST_CASE("the complete examples in docs/case-format.md read", "[config][unit]") {
  const std::string doc_path = std::string(TUMBLE_SOURCE_DIR) + "/docs/case-format.md";
  std::ifstream in(doc_path);
  REQUIRE(in);
  const std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  int complete = 0, blender = 0;
  for (std::size_t at = doc.find("```toml\n"); at != std::string::npos; at = doc.find("```toml\n", at)) {
    at += 8;
    const std::string block = doc.substr(at, doc.find("```", at) - at);
    if (block.find("[[material]]") == std::string::npos) continue;  // a fragment, not a case
    INFO(block);
    const CaseConfig c = read_case_text(block, "case-format.md example");
    if (c.is_blender()) ++blender;
    else CHECK(build_explicit_model(c).dt > 0.0);
    ++complete;
  }
  CHECK(complete == 2);
  CHECK(blender == 1);
}

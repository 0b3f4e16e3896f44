// Every example case shipped in cases/examples reads without error, and the
// explicit ones build a model (so the documentation's examples stay true).
#include <catch2/catch.hpp>

#include <filesystem>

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

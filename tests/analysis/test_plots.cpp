// Mixing-curve and rate plots through gnuplot (skipped with a warning where
// the build found no gnuplot).
#include "tumble/source_paths.hpp"
#include <catch2/catch.hpp>

#include <cstdlib>
#include <iterator>
#include <fstream>
#include <cmath>
#include <filesystem>

#include "analysis/gnuplot_runner.hpp"
#include "analysis/plots.hpp"
#include "io/png_file.hpp"

using namespace tumble::analysis;
using tumble::io::read_png;
using tumble::io::RgbImage;

namespace {

std::string tmp_path(const std::string& name) {
  std::filesystem::create_directories(TUMBLE_TEST_TMP);
  return std::string(TUMBLE_TEST_TMP) + "/" + name;
}

std::vector<MixingSample> curves() {
  // Model curves with k = 0.6, 0.2, 0.9 /rev; the radial index is unusable
  // in the first two samples, as in a run whose radial cells start empty.
  std::vector<MixingSample> s;
  for (int i = 0; i <= 80; ++i) {
    MixingSample m{};
    m.revolutions = i * 0.125;
    m.full.lacey = 1 - std::exp(-0.6 * m.revolutions);
    m.axial.lacey = 1 - std::exp(-0.2 * m.revolutions);
    m.radial.lacey = 1 - std::exp(-0.9 * m.revolutions);
    m.radial.status = i < 2 ? IndexStatus::no_usable_cells : IndexStatus::ok;
    s.push_back(m);
  }
  return s;
}

}  // namespace

TEST_CASE("mixing curves plot is written as a PNG when gnuplot exists", "[analysis]") {
  if (detail::gnuplot_binary().empty()) {
    WARN("gnuplot not found at configure time: plot test skipped");
    return;
  }
  const auto samples = curves();
  const IndexRates fits = fit_index_rates(samples);
  const std::string path = tmp_path("curves.png");
  std::filesystem::remove(path);
  std::string message;
  const bool ok = plot_mixing_curves(samples, path, "test_case 'quoted' title", &message, fits);
  INFO(message);
  REQUIRE(ok);
  const RgbImage img = read_png(path);
  CHECK(img.width == 1000);
  CHECK(img.height == 650);
  CHECK(std::filesystem::exists(tmp_path("curves.gp")));
  CHECK(std::filesystem::exists(tmp_path("curves.dat")));
  CHECK_FALSE(std::filesystem::exists(path + ".gnuplot-log"));
  // docs/analysis.md: `gnuplot curves.gp` in the plot's folder re-renders
  // it (the script names its data and image by file name alone).
  std::filesystem::remove(path);
  const std::string folder = std::filesystem::path(path).parent_path().string();
  const std::string command = "cd '" + folder + "' && '" + detail::gnuplot_binary() + "' curves.gp 2>&1";
  CHECK(std::system(command.c_str()) == 0);
  REQUIRE(std::filesystem::exists(path));
  CHECK(read_png(path).width == 1000);

  // A failed fit is not drawn as a line; a dashed key entry says why.
  IndexRates failed = fits;
  failed.axial.ok = false;
  failed.axial.message = "k reached its bound";
  REQUIRE(plot_mixing_curves(samples, path, "failed fit", &message, failed));
  std::ifstream script(tmp_path("curves.gp"));
  const std::string text((std::istreambuf_iterator<char>(script)), std::istreambuf_iterator<char>());
  CHECK_THAT(text, Catch::Matchers::Contains("keyentry with lines dt 2") &&
                       Catch::Matchers::Contains("no fit: k reached its bound"));
  CHECK(text.find("sprintf('fit: k = ") != std::string::npos);  // the fits that are ok still drawn
}

TEST_CASE("rate-vs-parameter plot is written, unusable fits left out", "[analysis]") {
  if (detail::gnuplot_binary().empty()) {
    WARN("gnuplot not found at configure time: plot test skipped");
    return;
  }
  std::vector<IndexRates> rates(3);
  const std::vector<double> blade{0.24, 0.10, 0.17};
  for (std::size_t i = 0; i < 3; ++i) {
    rates[i].full = {0.1 + blade[i], 0, 0, 10, true, ""};
    rates[i].axial = {0.3 - blade[i], 0, 0, 10, i != 1, ""};
    rates[i].radial = {0, 0, 0, 1, false, "need points"};
  }
  std::string message;
  const std::string path = tmp_path("rates.png");
  REQUIRE(plot_rate_vs_parameter(blade, rates, "blade length (m)", path, "sweep", &message));
  CHECK(read_png(path).width == 1000);
  CHECK_FALSE(plot_rate_vs_parameter({1.0}, rates, "x", path, "t", &message));
  CHECK_THAT(message, Catch::Contains("1 parameter values but 3"));
}

TEST_CASE("a plot with nothing usable returns false with a message", "[analysis]") {
  std::vector<MixingSample> s(3);
  for (auto& m : s) m.full.status = m.axial.status = m.radial.status = IndexStatus::single_species;
  std::string message;
  CHECK_FALSE(plot_mixing_curves(s, tmp_path("empty.png"), "empty", &message));
  CHECK_THAT(message, Catch::Contains("nothing to plot"));
}

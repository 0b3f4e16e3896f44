// Time-series and rates files: exact round trip and clear errors.
#include "tumble/source_paths.hpp"
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "analysis/time_series.hpp"

using namespace tumble::analysis;

namespace {

std::string tmp_path(const std::string& name) {
  std::filesystem::create_directories(TUMBLE_TEST_TMP);
  return std::string(TUMBLE_TEST_TMP) + "/" + name;
}

IndexResult make_index(double seed, IndexStatus status) {
  // Values with full 17-digit mantissas, so a lossy format would show.
  return {seed / 3.0, seed / 7.0, seed / 11.0, 0.5 + seed / 1e5, 100.0 / 3.0 + seed,
          static_cast<int>(seed * 10), 3, 0.0125, status};
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

}  // namespace

TEST_CASE("mixing time series CSV round-trips every field exactly", "[analysis]") {
  std::vector<MixingSample> samples;
  for (int i = 0; i < 4; ++i) {
    MixingSample s{};
    s.revolutions = i * 0.125;
    s.time_s = i * 0.125 * 6.0 + 1.0 / 3.0;
    s.full = make_index(1.1 + i, IndexStatus::ok);
    s.axial = make_index(2.2 + i, i == 2 ? IndexStatus::no_usable_cells : IndexStatus::ok);
    s.radial = make_index(3.3 + i, i == 3 ? IndexStatus::single_species : IndexStatus::ok);
    samples.push_back(s);
  }
  const std::string path = tmp_path("series.csv");
  write_time_series_csv(path, samples);

  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  CHECK(header.rfind("revolutions,time_s,lacey,rsd,axial_lacey,axial_rsd,radial_lacey,radial_rsd,cells_used,", 0) == 0);

  const std::vector<MixingSample> back = read_time_series_csv(path);
  REQUIRE(back.size() == samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    CHECK(back[i].revolutions == samples[i].revolutions);
    CHECK(back[i].time_s == samples[i].time_s);
    for (auto m : {&MixingSample::full, &MixingSample::axial, &MixingSample::radial}) {
      const IndexResult &a = samples[i].*m, &b = back[i].*m;
      CHECK(b.lacey == a.lacey);
      CHECK(b.rsd == a.rsd);
      CHECK(b.variance == a.variance);
      CHECK(b.p == a.p);
      CHECK(b.n_mean == a.n_mean);
      CHECK(b.cells_used == a.cells_used);
      CHECK(b.cells_skipped == a.cells_skipped);
      CHECK(b.cell_size == a.cell_size);
      CHECK(b.status == a.status);
    }
  }
}

TEST_CASE("time series reader names the file, line and column of bad content", "[analysis]") {
  const std::string path = tmp_path("bad_series.csv");
  std::vector<MixingSample> one(1);
  one[0].full = one[0].axial = one[0].radial = make_index(1.0, IndexStatus::ok);
  std::string text = format_time_series(one);

  write_text(path, text.substr(0, text.find(',')) + "\n0\n");
  CHECK_THROWS_WITH(read_time_series_csv(path), Catch::Contains("missing column(s) time_s"));

  std::string nan_text = text;
  nan_text.replace(nan_text.find('\n') + 1, 1, "nan");
  write_text(path, nan_text);
  CHECK_THROWS_WITH(read_time_series_csv(path), Catch::Contains(path + ":2: column 'revolutions'"));

  write_text(path, text + "1,2\n");
  CHECK_THROWS_WITH(read_time_series_csv(path), Catch::Contains(":3: 2 fields"));

  CHECK_THROWS_WITH(read_time_series_csv(tmp_path("does_not_exist.csv")), Catch::Contains("cannot open"));
}

TEST_CASE("rates CSV round-trips, messages with commas and quotes included", "[analysis]") {
  IndexRates rates{};
  rates.full = {0.35, 0.05, 1.0 / 3e3, 161, true, ""};
  rates.axial = {0.0123456789012345, -0.1, 2e-3, 80, true, "k * (N range) < 1e-3, \"flat\""};
  rates.radial = {1000.0, 0.0, 0.0, 5, false, "mixing faster than the sampling interval: k is a lower bound"};
  const std::string path = tmp_path("rates.csv");
  write_rates_csv(path, rates);
  const IndexRates back = read_rates_csv(path);
  for (auto m : {&IndexRates::full, &IndexRates::axial, &IndexRates::radial}) {
    const RateFit &a = rates.*m, &b = back.*m;
    CHECK(b.k == a.k);
    CHECK(b.m0 == a.m0);
    CHECK(b.rms_residual == a.rms_residual);
    CHECK(b.points == a.points);
    CHECK(b.ok == a.ok);
    CHECK(b.message == a.message);
  }
  write_text(path, "index,k,m0,rms_residual,points,ok,message\nfull,1,0,0,3,true,\n");
  CHECK_THROWS_WITH(read_rates_csv(path), Catch::Contains("no row for index 'axial'"));
}

TEST_CASE("non-finite values are refused rather than written", "[analysis]") {
  std::vector<MixingSample> one(1);
  one[0].revolutions = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(format_time_series(one), Catch::Contains("sample 0 revolutions"));
}

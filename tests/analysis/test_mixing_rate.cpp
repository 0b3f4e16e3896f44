// Mixing-rate fit M(N) = 1 - (1 - M0) e^{-kN} on synthetic curves of known
// k and M0.
#include <catch2/catch.hpp>
#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>
#include <random>

#include "analysis/mixing_rate.hpp"

using namespace tumble::analysis;

namespace {

struct Curve {
  std::vector<double> n, m;
};

// Samples every 1/8 revolution over [0, revs], as the driver takes them.
Curve model_curve(double k, double m0, double revs) {
  Curve c;
  for (int i = 0; i * 0.125 <= revs; ++i) {
    const double n = i * 0.125;
    c.n.push_back(n);
    c.m.push_back(1 - (1 - m0) * std::exp(-k * n));
  }
  return c;
}

// Deterministic noise of amplitude `amp` (no RNG: the same on every platform).
double noise(int i, double amp) { return amp * std::sin(2.4 * i + 0.3); }

}  // namespace

TEST_CASE("rate fit recovers k and M0 from an exact curve", "[analysis]") {
  for (const auto& [k, m0] : {std::pair{0.35, 0.05}, std::pair{1.2, -0.1}, std::pair{0.02, 0.3}}) {
    const Curve c = model_curve(k, m0, 20.0);
    const RateFit f = fit_mixing_rate(c.n, c.m);
    INFO("k = " << k << ", M0 = " << m0 << ": " << f.message);
    REQUIRE(f.ok);
    CHECK(f.points == static_cast<int>(c.n.size()));
    CHECK(f.k == Approx(k).epsilon(1e-8));
    CHECK(f.m0 == Approx(m0).margin(1e-8));
    CHECK(f.rms_residual < 1e-9);
    CHECK(mixing_model(f, 3.0) == Approx(1 - (1 - m0) * std::exp(-k * 3.0)).epsilon(1e-8));
  }
}

TEST_CASE("rate fit with small deterministic noise matches the linearised least-squares shift", "[analysis]") {
  // Noise eps_i moves the least-squares optimum by, to first order,
  // d(A, k) = (J^T J)^{-1} J^T eps with A = 1 - M0, J_i = (-e^{-kN_i}, A N_i e^{-kN_i})
  // at the true parameters. The optimum can be no worse than the true
  // parameters, whose rms residual is rms(eps). The curve runs into M > 1 at
  // late times, points the starting guess must ignore.
  const double k = 0.35, m0 = 0.05, amp = 0.01;
  Curve c = model_curve(k, m0, 20.0);
  Eigen::MatrixXd jac(c.n.size(), 2);
  Eigen::VectorXd eps(c.n.size());
  int above_one = 0;
  for (std::size_t i = 0; i < c.n.size(); ++i) {
    eps(i) = noise(static_cast<int>(i), amp);
    c.m[i] += eps(i);
    if (c.m[i] >= 1) ++above_one;
    const double e = std::exp(-k * c.n[i]);
    jac(i, 0) = -e;
    jac(i, 1) = (1 - m0) * c.n[i] * e;
  }
  REQUIRE(above_one > 10);
  const Eigen::Vector2d shift = (jac.transpose() * jac).ldlt().solve(jac.transpose() * eps);
  const double rms_eps = std::sqrt(eps.squaredNorm() / eps.size());

  const RateFit f = fit_mixing_rate(c.n, c.m);
  INFO(f.message << " k = " << f.k << " M0 = " << f.m0 << " predicted dk = " << shift(1));
  REQUIRE(f.ok);
  CHECK(f.rms_residual <= rms_eps);
  // Second-order terms are O(|shift|^2 / k): allow 10 % of the shift.
  CHECK(f.k == Approx(k + shift(1)).margin(0.1 * std::fabs(shift(1)) + 1e-6));
  CHECK(f.m0 == Approx(m0 - shift(0)).margin(0.1 * std::fabs(shift(0)) + 1e-6));
  CHECK(std::fabs(f.k - k) < 0.05 * k);
}

TEST_CASE("rate fit reports curves it cannot fit instead of inventing a rate", "[analysis]") {
  SECTION("a single revolution value") {
    const RateFit f = fit_mixing_rate({1.0, 1.0}, {0.3, 0.4});
    CHECK_FALSE(f.ok);
    CHECK_THAT(f.message, Catch::Contains("distinct"));
  }
  SECTION("no points") {
    const RateFit f = fit_mixing_rate({}, {});
    CHECK_FALSE(f.ok);
    CHECK(f.points == 0);
  }
  SECTION("already mixed: M = 1 throughout leaves k undetermined") {
    const RateFit f = fit_mixing_rate({0, 1, 2, 3}, {1, 1, 1, 1});
    CHECK_FALSE(f.ok);
    CHECK(f.m0 == Approx(1.0));
    CHECK(std::isfinite(f.k));
  }
  SECTION("mixed within the first sampling interval: k is only a lower bound") {
    const RateFit f = fit_mixing_rate({0, 0.125, 0.25, 0.375, 0.5}, {0, 1, 1, 1, 1});
    CHECK_FALSE(f.ok);
    CHECK(std::isfinite(f.k));
    CHECK(f.k * 0.125 > 10);
    CHECK_THAT(f.message, Catch::Contains("lower bound"));
  }
  SECTION("a falling index: k held at its bound of 0, and the summary says so") {
    const RateFit f = fit_mixing_rate({0, 1, 2, 3, 4}, {0.9, 0.85, 0.8, 0.78, 0.75});
    CHECK(f.ok);
    CHECK(f.k == 0.0);
    CHECK_THAT(f.message, Catch::Contains("at its bound"));
    CHECK(rate_summary(f) == "0 (" + f.message + ")");
    RateFit rising = f;
    rising.k = 0.25;
    rising.message.clear();
    CHECK(rate_summary(rising) == "0.25");
  }
  SECTION("inconsistent input throws") {
    CHECK_THROWS_AS(fit_mixing_rate({0, 1}, {0.1}), std::invalid_argument);
    CHECK_THROWS_WITH(fit_mixing_rate({0, -1}, {0.1, 0.2}), Catch::Contains("negative"));
  }
}

TEST_CASE("index rates use only samples whose index is valid", "[analysis]") {
  // A sample whose status is not ok (lacey 0) would drag the fit away from
  // the exact curve if it were used.
  const double k = 0.5, m0 = 0.0;
  const Curve c = model_curve(k, m0, 10.0);
  std::vector<MixingSample> samples;
  for (std::size_t i = 0; i < c.n.size(); ++i) {
    MixingSample s{};
    s.revolutions = c.n[i];
    for (IndexResult* r : {&s.full, &s.axial, &s.radial}) {
      r->lacey = c.m[i];
      r->status = IndexStatus::ok;
    }
    if (i == 40) {
      s.axial.lacey = 0.0;
      s.axial.status = IndexStatus::no_usable_cells;
    }
    samples.push_back(s);
  }
  const IndexRates rates = fit_index_rates(samples);
  CHECK(rates.full.k == Approx(k).epsilon(1e-8));
  CHECK(rates.axial.k == Approx(k).epsilon(1e-8));
  CHECK(rates.axial.points == static_cast<int>(c.n.size()) - 1);
  CHECK(rates.radial.points == static_cast<int>(c.n.size()));
}

TEST_CASE("rate fit's standard error of k matches the spread of k over noisy repeats", "[analysis]") {
  // Independent check of k_stderr: refit the same curve with many
  // realisations of Gaussian noise of known sigma; the standard deviation of
  // the fitted k over the repeats is what the standard error estimates.
  const double k = 0.35, m0 = 0.05, sigma = 0.01;
  const Curve clean = model_curve(k, m0, 20.0);
  std::mt19937 rng(12345);
  std::normal_distribution<double> gauss(0.0, sigma);
  constexpr int repeats = 400;
  double sum = 0, sum_sq = 0, stderr_sum = 0;
  for (int r = 0; r < repeats; ++r) {
    Curve c = clean;
    for (double& m : c.m) m += gauss(rng);
    const RateFit f = fit_mixing_rate(c.n, c.m);
    REQUIRE(f.ok);
    REQUIRE(std::isfinite(f.k_stderr));
    sum += f.k;
    sum_sq += f.k * f.k;
    stderr_sum += f.k_stderr;
  }
  const double mean = sum / repeats;
  const double spread = std::sqrt((sum_sq - repeats * mean * mean) / (repeats - 1));
  const double reported = stderr_sum / repeats;
  INFO("spread of k " << spread << ", mean reported standard error " << reported);
  // 400 repeats give the spread to about 1/sqrt(2 * 400) = 3.5 %.
  CHECK(reported == Approx(spread).epsilon(0.15));

  const RateFit exact = fit_mixing_rate(clean.n, clean.m);
  CHECK(exact.k_stderr < 1e-8);
  const RateFit two = fit_mixing_rate({0.0, 1.0}, {0.1, 0.5});
  CHECK(std::isnan(two.k_stderr));
}

#include "analysis/mixing_rate.hpp"

#include <cstdio>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tumble::analysis {
namespace {

// Internally the model is 1 - A e^{-kN} with A = 1 - M0.
struct Params {
  double a;
  double k;
};

double sum_sq_residual(const std::vector<double>& n, const std::vector<double>& m, const Params& p) {
  double s = 0.0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double r = 1.0 - p.a * std::exp(-p.k * n[i]) - m[i];
    s += r * r;
  }
  return s;
}

// Weighted linear least squares of y = ln(1 - M) on N with weights (1 - M)^2,
// which undoes the amplification of noise by the logarithm near M = 1
// (the usual weighting for log-linearised exponentials).
Params starting_guess(const std::vector<double>& n, const std::vector<double>& m) {
  double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  int used = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!(m[i] < 1.0)) continue;
    const double d = 1.0 - m[i];
    const double w = d * d;
    if (!(w > 1e-300)) continue;  // keeps log() away from 0
    const double y = std::log(d);
    sw += w;
    sx += w * n[i];
    sy += w * y;
    sxx += w * n[i] * n[i];
    sxy += w * n[i] * y;
    ++used;
  }
  double span = 0.0;
  for (double x : n) span = std::max(span, x);
  const double k_default = span > 0.0 ? 1.0 / span : 1.0;
  if (used == 0) return {0.0, k_default};
  const double det = sw * sxx - sx * sx;
  if (used < 2 || !(det > 1e-12 * sw * sxx)) return {std::exp(sy / sw), k_default};
  const double slope = (sw * sxy - sx * sy) / det;
  const double intercept = (sy - slope * sx) / sw;
  // The clamp only matters for data far from N = 0 with a steep slope.
  return {std::exp(std::min(intercept, 50.0)), std::max(-slope, 0.0)};
}

// The usual linearised estimate: covariance s^2 (J^T J)^-1 at the minimum
// (e.g. Bates & Watts 1988, Nonlinear Regression Analysis, section 2.3).
double k_standard_error(const std::vector<double>& n, const Params& p, double cost) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (n.size() < 3) return nan;
  Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
  for (double x : n) {
    const double e = std::exp(-p.k * x);
    const Eigen::Vector2d j(-e, p.a * x * e);
    jtj += j * j.transpose();
  }
  const double det = jtj.determinant();
  if (!(det > 1e-14 * jtj(0, 0) * jtj(1, 1)) || !(det > 0.0)) return nan;
  const double s2 = cost / static_cast<double>(n.size() - 2);
  return std::sqrt(s2 * jtj(0, 0) / det);
}

}  // namespace

double mixing_model(const RateFit& fit, double revolutions) {
  return 1.0 - (1.0 - fit.m0) * std::exp(-fit.k * revolutions);
}

RateFit fit_mixing_rate(const std::vector<double>& revolutions, const std::vector<double>& M) {
  if (revolutions.size() != M.size())
    throw std::invalid_argument("mixing rate fit: " + std::to_string(revolutions.size()) +
                                " revolutions but " + std::to_string(M.size()) + " index values");
  for (std::size_t i = 0; i < M.size(); ++i) {
    if (!std::isfinite(revolutions[i]) || !std::isfinite(M[i]))
      throw std::invalid_argument("mixing rate fit: point " + std::to_string(i) + " is not finite");
    if (revolutions[i] < 0.0)
      throw std::invalid_argument("mixing rate fit: point " + std::to_string(i) +
                                  " has negative revolutions " + std::to_string(revolutions[i]));
  }
  RateFit fit{0.0, 0.0, 0.0, static_cast<int>(M.size()), false, ""};
  std::vector<double> distinct = revolutions;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() < 2) {
    fit.message = "need points at 2 or more distinct revolutions, got " + std::to_string(distinct.size());
    if (!M.empty()) fit.m0 = M.front();
    return fit;
  }

  const std::size_t n = M.size();
  // Cap on k so that k N never overflows; at the cap e^{-k dN} < e^{-1000},
  // so a fit there is reported as a lower bound below.
  double min_spacing = distinct.back();
  for (std::size_t i = 1; i < distinct.size(); ++i)
    min_spacing = std::min(min_spacing, distinct[i] - distinct[i - 1]);
  const double k_cap = 1e3 / std::max(min_spacing, 1e-9 * distinct.back());
  Params p = starting_guess(revolutions, M);
  p.k = std::min(p.k, k_cap);
  double cost = sum_sq_residual(revolutions, M, p);
  double lambda = 1e-3;
  bool converged = false;
  constexpr int max_iterations = 500;
  for (int it = 0; it < max_iterations && !converged; ++it) {
    Eigen::Matrix2d jtj = Eigen::Matrix2d::Zero();
    Eigen::Vector2d jtr = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const double e = std::exp(-p.k * revolutions[i]);
      const double r = 1.0 - p.a * e - M[i];
      const Eigen::Vector2d j(-e, p.a * revolutions[i] * e);  // d r / d(A, k)
      jtj += j * j.transpose();
      jtr += j * r;
    }
    const double dmax = std::max(jtj(0, 0), jtj(1, 1));
    if (!(dmax > 0.0) || jtr.norm() <= 1e-15 * std::sqrt(dmax) * (std::sqrt(cost) + 1e-300)) {
      converged = true;
      break;
    }
    // Marquardt's scaling by diag(J^T J), floored so a vanishing column
    // (A = 0 leaves k free) keeps the system positive definite.
    const Eigen::Vector2d scale(std::max(jtj(0, 0), 1e-12 * dmax), std::max(jtj(1, 1), 1e-12 * dmax));
    bool accepted = false;
    while (!accepted && lambda < 1e12) {
      Eigen::Matrix2d a = jtj;
      a.diagonal() += lambda * scale;
      const Eigen::Vector2d step = a.ldlt().solve(-jtr);
      Params trial{p.a + step(0), std::clamp(p.k + step(1), 0.0, k_cap)};
      const double trial_cost = sum_sq_residual(revolutions, M, trial);
      if (trial_cost <= cost) {
        const double change = std::fabs(trial.a - p.a) + std::fabs(trial.k - p.k);
        const double size = std::fabs(p.a) + std::fabs(p.k);
        converged = change <= 1e-12 * (size + 1e-12) || cost - trial_cost <= 1e-15 * cost;
        p = trial;
        cost = trial_cost;
        lambda = std::max(lambda / 10.0, 1e-12);
        accepted = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!accepted) converged = true;  // no descent left at any damping: a minimum
  }

  fit.k = p.k;
  fit.m0 = 1.0 - p.a;
  fit.rms_residual = std::sqrt(cost / static_cast<double>(n));
  fit.k_stderr = k_standard_error(revolutions, p, cost);
  fit.ok = true;
  const double span = distinct.back() - distinct.front();
  if (std::fabs(p.a) <= 1e-9) {
    fit.ok = false;
    fit.message = "index already at 1 (M0 = 1): k undetermined";
  } else if (p.k * (distinct[1] - distinct[0]) > 10.0) {
    // e^{-k dN} < 5e-5: all of the change happens before the second sample,
    // so the data bound k from below only (and the cost flattens out as k
    // grows, so the iteration need not have converged).
    fit.ok = false;
    fit.message = "mixing faster than the sampling interval: k is a lower bound";
  } else if (!converged) {
    fit.ok = false;
    fit.message = "fit did not converge in " + std::to_string(max_iterations) + " iterations";
  } else if (p.k == 0.0) {
    fit.message = "k = 0 at its bound: the index does not rise over the data";
  } else if (p.k * span < 1e-3) {
    fit.message = "k * (N range) < 1e-3: the curve is nearly flat, k is poorly determined";
  }
  return fit;
}

IndexRates fit_index_rates(const std::vector<MixingSample>& samples) {
  auto fit_one = [&](const IndexResult MixingSample::*which) {
    std::vector<double> n, m;
    for (const MixingSample& s : samples) {
      const IndexResult& r = s.*which;
      if (!r.ok()) continue;
      n.push_back(s.revolutions);
      m.push_back(r.lacey);
    }
    return fit_mixing_rate(n, m);
  };
  return {fit_one(&MixingSample::full), fit_one(&MixingSample::axial), fit_one(&MixingSample::radial)};
}

std::string rate_summary(const RateFit& fit) {
  if (!fit.ok) return "n/a (" + fit.message + ")";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", fit.k);
  // An ok fit can still carry a note (k held at its bound of 0): a bare "0"
  // would read as a measured rate of zero.
  return fit.message.empty() ? std::string(text) : std::string(text) + " (" + fit.message + ")";
}

}  // namespace tumble::analysis

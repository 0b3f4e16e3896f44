// analysis/mixing_rate: first-order mixing kinetics M(N) = 1 - (1 - M0) e^{-kN}
// fitted over revolutions N (SPEC.md section 4; the first-order model of
// mixing as used e.g. by Lacey 1954 and Fan, Chen & Lai 1990).
#pragma once
#include <limits>
#include <string>
#include <vector>

#include "analysis/mixing_indices.hpp"

namespace tumble::analysis {

struct RateFit {
  double k;             // mixing rate per revolution, >= 0
  double m0;            // fitted index at N = 0
  double rms_residual;  // sqrt(mean (model - M)^2) over the points fitted
  int points;           // points fitted
  bool ok;
  std::string message;  // why ok is false, or a remark on a fit that is ok
  // Asymptotic standard error of k from the fit alone: sqrt(s^2 [(J^T J)^-1]_kk)
  // at the minimum, s^2 = sum of squared residuals / (points - 2). NaN with
  // fewer than 3 points or a singular J^T J. Successive samples of one run
  // are correlated, so this understates the run-to-run spread; a second
  // seed measures that (docs/analysis.md).
  double k_stderr = std::numeric_limits<double>::quiet_NaN();
};

// Least squares over (M0, k) by Levenberg-Marquardt (Marquardt 1963, SIAM J.
// Appl. Math. 11:431), k kept >= 0 by projection, started from the weighted
// linear fit of ln(1 - M) = ln(1 - M0) - k N over the points with M < 1.
// ok is false (with k and m0 from the best iterate, finite) when fewer than 2
// distinct N are given, when the data are flat at M = 1 (k undetermined) or
// when the iteration does not converge, or when k dN > 10 for the first
// sampling interval dN (mixing faster than the sampling: k is a lower bound).
// Throws std::invalid_argument for sizes that differ, a non-finite value or
// a negative N.
RateFit fit_mixing_rate(const std::vector<double>& revolutions, const std::vector<double>& M);

// The model at N for a fit (also for ones that are not ok).
double mixing_model(const RateFit& fit, double revolutions);

// "0.1234" for a fit that is ok, followed by " (<note>)" when it carries
// one (k held at its bound), else "n/a (<why>)", for summaries.
std::string rate_summary(const RateFit& fit);

struct IndexRates {
  RateFit full, axial, radial;
};

// Fits each index over the samples whose index status is ok.
IndexRates fit_index_rates(const std::vector<MixingSample>& samples);

}  // namespace tumble::analysis

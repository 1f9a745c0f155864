#include "robust.hpp"

#include <algorithm>
#include <cmath>

#include <ceres/jet.h>

#include "slasim/jet.hpp"
#include "slasim/studies.hpp"

namespace slasim::optimizer {

namespace {

constexpr int kChunk = 30;  // coordinates per Jet pass, as the sensitivity study does

// The standard deviation of a coordinate's perturbation: uniform on +-T, or normal, 3 sigma = T.
double sigmaOf(const RobustSpec& r) { return r.distribution == Distribution::Uniform ? r.tolerance / std::sqrt(3.0) : r.tolerance / 3.0; }

// A study of the design at x: every hard-point coordinate a variable, the problem's targets.
Problem studyAt(const Problem& problem, const std::vector<double>& x) {
  Problem study;
  study.design = problem.designAt(x);
  study.variables = allCoordinates(study.design);
  study.targets = problem.targets;
  return study;
}

}  // namespace

double normalQuantile(double q) {
  // Bisection on the normal CDF, 0.5 erfc(-z / sqrt 2): exact to the last bits, and fast enough
  // for the few calls a search makes.
  double lo = -10.0, hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < q ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

bool updateRobustShifts(const Problem& problem, const std::vector<double>& x, ConstraintPlan& plan) {
  bool any = false;
  for (const PlanEntry& e : plan.entries) any = any || (e.target >= 0 && problem.targets[e.target].robust);
  if (!any) return true;
  const Problem study = studyAt(problem, x);
  const std::vector<double> x0 = study.start();
  const std::size_t n = x0.size();
  // The Jacobian of every source (statistics, curves, rides) with respect to every coordinate.
  using J = ceres::Jet<double, kChunk>;
  std::vector<std::vector<double>> d_stat(study.targets.size(), std::vector<double>(n)), d_ride = d_stat;
  std::vector<std::vector<std::vector<double>>> d_curve(study.targets.size());
  std::vector<J> xj(n);
  for (std::size_t first = 0; first < n; first += kChunk) {
    const std::size_t last = std::min(n, first + kChunk);
    for (std::size_t i = 0; i < n; ++i) xj[i] = i >= first && i < last ? J(x0[i], static_cast<int>(i - first)) : J(x0[i]);
    TargetValues<J> v;
    if (evaluateTargets(study, xj.data(), v) != Feasibility::Ok) return false;
    for (std::size_t t = 0; t < study.targets.size(); ++t) {
      d_curve[t].resize(v.curves[t].size(), std::vector<double>(n));
      for (std::size_t i = first; i < last; ++i) {
        const int k = static_cast<int>(i - first);
        d_stat[t][i] = v.statistics[t].v[k];
        d_ride[t][i] = v.rides[t].v[k];
        for (std::size_t p = 0; p < v.curves[t].size(); ++p) d_curve[t][p][i] = v.curves[t][p].v[k];
      }
    }
  }
  const double tiny = 0.0;
  for (PlanEntry& e : plan.entries) {
    if (e.target < 0 || !problem.targets[e.target].robust) continue;
    const RobustSpec& r = *problem.targets[e.target].robust;
    const double z = normalQuantile(r.quantile), sigma_c = sigmaOf(r);
    double variance = tiny;
    for (std::size_t i = 0; i < n; ++i) {
      double d = e.position < 0 ? d_stat[e.target][i] : d_curve[e.target][e.position][i];
      if (e.relative_to_ride) d -= d_ride[e.target][i];
      variance += d * d * sigma_c * sigma_c;
    }
    e.shift = z * std::sqrt(variance);
  }
  return true;
}

RobustCheck monteCarloCheck(const Problem& problem, const std::vector<double>& x, int j, int samples, unsigned seed) {
  const Target& t = problem.targets[j];
  const RobustSpec& r = *t.robust;
  Problem study = studyAt(problem, x);
  study.targets = {t};
  // The linear estimate beside it: the statistic +- z sigma, sigma from its exact Jacobian.
  double linear_sigma = NAN, nominal = NAN;
  {
    const std::vector<double> x0 = study.start();
    using J = ceres::Jet<double, kChunk>;
    std::vector<J> xj(x0.size());
    double variance = 0.0;
    for (std::size_t first = 0; first < x0.size(); first += kChunk) {
      const std::size_t last = std::min(x0.size(), first + kChunk);
      for (std::size_t i = 0; i < x0.size(); ++i) xj[i] = i >= first && i < last ? J(x0[i], static_cast<int>(i - first)) : J(x0[i]);
      TargetValues<J> v;
      if (evaluateTargets(study, xj.data(), v) != Feasibility::Ok) break;
      nominal = v.statistics[0].a;
      for (std::size_t i = first; i < last; ++i) variance += std::pow(v.statistics[0].v[static_cast<int>(i - first)] * sigmaOf(r), 2);
      if (last == x0.size()) linear_sigma = std::sqrt(variance);
    }
  }
  ToleranceSpec spec;
  spec.tolerance.fill(r.tolerance);
  spec.distribution = r.distribution;
  spec.samples = samples;
  spec.seed = seed;
  const MonteCarloSamples s = sampleStudy(study, spec);
  RobustCheck c;
  c.samples = samples;
  for (unsigned char o : s.outcome) c.failed += o != 0 ? 1 : 0;
  double se_high = 0.0, se_low = 0.0;
  c.high = quantileOf(s.values, r.quantile, &se_high);
  c.low = quantileOf(s.values, 1.0 - r.quantile, &se_low);
  // The side the target bounds: a max target's q-quantile, a min target's (1 - q)-quantile, a
  // value target's worse side.
  const bool upper = t.max.has_value() || (t.value && std::abs(c.high - *t.value) >= std::abs(c.low - *t.value));
  c.monte_carlo = upper ? c.high : c.low;
  c.standard_error = upper ? se_high : se_low;
  c.linear = nominal + (upper ? 1.0 : -1.0) * normalQuantile(r.quantile) * linear_sigma;
  c.met = c.failed == 0 && robustShortfall(t, c) <= 0.0;
  return c;
}

}  // namespace slasim::optimizer

namespace slasim {

double robustShortfall(const Target& t, const RobustCheck& c) {
  if (!std::isfinite(c.low) || !std::isfinite(c.high)) return INFINITY;
  if (t.value) return std::max({0.0, c.high - (*t.value + t.tolerance), (*t.value - t.tolerance) - c.low});
  double s = 0.0;
  if (t.max) s = std::max(s, c.high - *t.max);
  if (t.min) s = std::max(s, *t.min - c.low);
  return s;
}

}  // namespace slasim

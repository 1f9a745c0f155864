#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include "slasim/constants.hpp"
#include "slasim/studies.hpp"

namespace slasim {

namespace {

// A counter-based stream: the k-th uniform of coordinate c of sample i depends only on
// (seed, i, c, k), never on which thread draws it or in what order.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double uniform01(std::uint64_t seed, std::uint64_t sample, int coordinate, int k) {
  const std::uint64_t h = splitmix64(splitmix64(splitmix64(seed) ^ sample) ^ (std::uint64_t(coordinate) * 4 + k));
  return (static_cast<double>(h >> 11) + 0.5) * (1.0 / 9007199254740992.0);  // in (0, 1)
}

// A perturbation of coordinate c: uniform on [-T, T], or normal with sigma = T / 3.
double perturbation(const ToleranceSpec& spec, std::uint64_t sample, int c) {
  const double t = spec.tolerance[c];
  if (t == 0.0) return 0.0;
  const double u1 = uniform01(spec.seed, sample, c, 0);
  if (spec.distribution == Distribution::Uniform) return t * (2.0 * u1 - 1.0);
  const double u2 = uniform01(spec.seed, sample, c, 1);
  return (t / 3.0) * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);  // Box-Muller
}

// Linear-interpolated percentile of sorted values (q in [0, 1]).
double percentile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double pos = q * (sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - lo) * (sorted[hi] - sorted[lo]);
}

}  // namespace

MonteCarloSamples sampleStudy(const Problem& study, const ToleranceSpec& spec) {
  const std::vector<double> x0 = study.start();
  std::vector<int> index;  // each coordinate's place in spec.tolerance (and in the random streams)
  for (const Variable& v : study.variables) index.push_back(coordinateOf(v, study.design.frame));
  const std::size_t n_stats = study.targets.size();
  const int total = spec.samples;

  // Only each sample's statistics are kept (NaN row: the sample failed), plus why it failed.
  MonteCarloSamples out;
  out.per_sample = n_stats;
  out.values.assign(static_cast<std::size_t>(total) * n_stats, std::numeric_limits<double>::quiet_NaN());
  out.outcome.assign(total, 0);
  std::vector<double>& values = out.values;
  std::vector<unsigned char>& outcome = out.outcome;
  std::atomic<int> next{0}, done{0};
  auto worker = [&] {
    std::vector<double> x(x0.size());
    TargetValues<double> v;
    constexpr int kChunk = 64;
    for (int begin; (begin = next.fetch_add(kChunk)) < total;) {
      const int end = std::min(total, begin + kChunk);
      for (int i = begin; i < end; ++i) {
        for (std::size_t c = 0; c < x.size(); ++c) x[c] = x0[c] + perturbation(spec, i, index[c]);
        const Feasibility f = evaluateTargets(study, x.data(), v);
        outcome[i] = static_cast<unsigned char>(f);
        if (f == Feasibility::Ok) std::copy(v.statistics.begin(), v.statistics.end(), values.begin() + i * n_stats);
      }
      done.fetch_add(end - begin);
    }
  };
  const int threads = std::max(1, spec.threads > 0 ? spec.threads : static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  while (done.load() < total) {
    if (spec.progress) spec.progress(done.load(), total);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (std::thread& t : pool) t.join();
  if (spec.progress) spec.progress(total, total);
  return out;
}

double quantileOf(std::vector<double> values, double q, double* standard_error) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  std::sort(values.begin(), values.end());
  const double n = static_cast<double>(values.size());
  if (standard_error) {
    // The one-sigma band of the binomial count below the quantile, read off the order statistics.
    const double band = std::sqrt(q * (1.0 - q) / std::max(1.0, n));
    *standard_error = 0.5 * (percentile(values, std::min(1.0, q + band)) - percentile(values, std::max(0.0, q - band)));
  }
  return percentile(values, q);
}

ToleranceResult toleranceStudy(const Design& design, const std::vector<StatisticRef>& statistics, const ToleranceSpec& spec) {
  Feasibility why = Feasibility::Ok;
  const std::optional<Sensitivity> nominal = sensitivity(design, statistics, &why);
  if (!nominal) throw std::runtime_error("the nominal design cannot be evaluated: " + std::string(describe(why)));

  const std::vector<Variable> coordinates = allCoordinates(design);
  const Problem problem = studyProblem(design, coordinates, statistics);
  std::vector<int> index;
  for (const Variable& v : coordinates) index.push_back(coordinateOf(v, design.frame));
  const std::size_t n_stats = statistics.size();
  const int total = spec.samples;
  const MonteCarloSamples samples = sampleStudy(problem, spec);
  const std::vector<double>& values = samples.values;
  const std::vector<unsigned char>& outcome = samples.outcome;

  ToleranceResult r;
  r.samples = total;
  for (int i = 0; i < total; ++i) {
    if (outcome[i] != 0) {
      ++r.failed;
      ++r.failed_by[outcome[i]];
    }
  }
  for (std::size_t s = 0; s < n_stats; ++s) {
    std::vector<double> column;
    column.reserve(total - r.failed);
    for (int i = 0; i < total; ++i)
      if (outcome[i] == 0) column.push_back(values[i * n_stats + s]);
    StatisticSummary summary;
    summary.nominal = nominal->values[s];
    double linear = 0.0;
    for (std::size_t c = 0; c < coordinates.size(); ++c) {
      const double t = spec.tolerance[index[c]];
      const double sigma = spec.distribution == Distribution::Uniform ? t / std::sqrt(3.0) : t / 3.0;
      linear += std::pow(nominal->jacobian[s][c] * sigma, 2);
    }
    summary.linear_std = std::sqrt(linear);
    const double round_off = kRoundOff * std::max(1.0, std::abs(summary.nominal));
    summary.constant = summary.linear_std == 0.0 && !column.empty() &&
                       std::all_of(column.begin(), column.end(), [&](double x) { return std::abs(x - summary.nominal) <= round_off; });
    if (summary.constant) {
      summary.mean = summary.min = summary.max = summary.p05 = summary.p95 = summary.nominal;
    } else if (!column.empty()) {
      double sum = 0.0;
      for (double x : column) sum += x;  // in sample order: the same sum for any thread count
      summary.mean = sum / column.size();
      double sq = 0.0;
      for (double x : column) sq += (x - summary.mean) * (x - summary.mean);
      summary.std = column.size() > 1 ? std::sqrt(sq / (column.size() - 1)) : 0.0;
      std::sort(column.begin(), column.end());
      summary.min = column.front();
      summary.max = column.back();
      summary.p05 = percentile(column, 0.05);
      summary.p95 = percentile(column, 0.95);
      summary.histogram.assign(kHistogramBins, 0);
      const double span = summary.max - summary.min;
      for (double x : column) {
        const int bin = span > 0.0 ? static_cast<int>((x - summary.min) / span * kHistogramBins) : 0;
        ++summary.histogram[std::min(bin, kHistogramBins - 1)];
      }
    }
    r.statistics.push_back(summary);
  }
  return r;
}

}  // namespace slasim

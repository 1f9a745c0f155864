// Judging candidates by a fresh re-analysis (not the search's own evaluation): the targets'
// statistics and the constraints' margins.
#include <algorithm>
#include <cmath>
#include <limits>

#include "slasim/analysis.hpp"
#include "slasim/load_targets.hpp"
#include "slasim/optimize.hpp"
#include "slasim/packaging.hpp"

namespace slasim {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> reanalyseTargets(const Problem& problem, const std::vector<double>& x, bool* assembles) {
  std::vector<double> out(problem.targets.size(), kNaN);
  const Design d = problem.designAt(x);
  if (assembles) *assembles = false;
  if (checkLinkage(d.hardpoints, d.layout)) return out;
  unsigned motions = 0;
  for (const Target& t : problem.targets) motions |= bitOf(t.motion);
  const Analysis a = analyze(d, AnalyzeOptions{0.0, motions});
  for (const MotionInfo& m : kMotionInfo) {
    const MotionResult* r = a.result(m.motion);
    if ((motions & bitOf(m.motion)) && (!r || !r->complete())) return out;
  }
  if (!a.heave().complete()) return out;
  if (assembles) *assembles = true;
  for (std::size_t j = 0; j < problem.targets.size(); ++j) {
    const Target& t = problem.targets[j];
    const std::optional<double> s = t.loads ? loadTargetStatistic(d, a, t) : a.statistic(t.motion, t.metric, t.statistic, t.window);
    if (s) out[j] = *s;
  }
  return out;
}

std::vector<double> constraintMargins(const Problem& problem, const std::vector<double>& x) {
  std::vector<double> out(problem.constraints.size(), kNaN);
  if (problem.constraints.empty()) return out;
  const Design d = problem.designAt(x);
  if (checkLinkage(d.hardpoints, d.layout)) return out;
  const Corner<double> corner = makeCorner(d.hardpoints, d.layout);
  std::optional<Analysis> sweeps;  // for joint angles
  for (std::size_t i = 0; i < problem.constraints.size(); ++i) {
    const Constraint& k = problem.constraints[i];
    if (k.type != ConstraintType::JointAngle) {
      const std::vector<double> rows = rideConstraintRows(k, corner, d.hardpoints, d.vehicle);
      double worst = -std::numeric_limits<double>::infinity();
      for (double g : rows) worst = std::max(worst, k.type == ConstraintType::OnPlane ? std::abs(g) : g);
      out[i] = -worst;
      continue;
    }
    if (!sweeps) sweeps = analyze(d, AnalyzeOptions{0.0, kHeave | kSteer});
    if (!std::all_of(sweeps->motions.begin(), sweeps->motions.end(), [](const MotionResult& m) { return m.complete(); })) continue;
    const HardPoint joint = k.points.front();
    const Vec3<double> ride = jointDirection(corner, sweeps->heave().sweep.ride().pose(), joint);
    double largest = 0.0;
    for (const MotionResult& m : sweeps->motions) {
      for (const SweepPosition& p : m.sweep.positions) {
        const double c = std::clamp(jointCosine(corner, p.pose(), joint, ride), -1.0, 1.0);
        largest = std::max(largest, std::acos(c) * kDegreesPerRadian);
      }
    }
    out[i] = k.value - largest;
  }
  return out;
}

bool constraintMet(const Constraint& c, double margin) {
  if (!std::isfinite(margin)) return false;
  return c.type == ConstraintType::OnPlane ? margin >= -1e-9 : margin >= 0.0;
}

}  // namespace slasim

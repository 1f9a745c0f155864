#include "slasim/travel_solver.hpp"

#include "slasim/bisection.hpp"

#include <algorithm>
#include <cmath>

namespace slasim {

namespace {

bool sameAngle(double a, double b) { return std::abs(a - b) <= kSameAngle * (1.0 + std::abs(a)); }

}  // namespace

Reach reachOf(Assembly a) {
  switch (a) {
    case Assembly::UpperArmCannotReach: return Reach::UpperArmCannotReach;
    case Assembly::TieRodCannotReach: return Reach::TieRodCannotReach;
    case Assembly::RodCannotReach: return Reach::RodCannotReach;
    case Assembly::DropLinkCannotReach: return Reach::DropLinkCannotReach;
    case Assembly::StrutCannotReach: return Reach::StrutCannotReach;
    case Assembly::Ok: break;
  }
  return Reach::Ok;
}

TravelSolver::TravelSolver(const Corner<double>& corner, double rack) : corner_(corner), rack_(rack) {}

Assembly TravelSolver::evaluate(double angle, Pose<double>& pose) const {
  return poseAt(corner_, Inputs<double>{angle, rack_}, pose);
}

bool TravelSolver::evaluate(double angle, double& travel, double& slope, Pose<double>* pose, PoseRates<double>* rates) const {
  Pose<double> local;
  Pose<double>& p = pose ? *pose : local;
  if (evaluate(angle, p) != Assembly::Ok) return false;
  travel = p.travel;
  const PoseRates<double> r = armRates(corner_, p);
  slope = travelRate(corner_, p, r);
  if (rates) *rates = r;
  return std::isfinite(travel) && std::isfinite(slope);
}

std::optional<double> TravelSolver::exactSlope(double angle) const {
  double h, slope;
  if (!evaluate(angle, h, slope, nullptr)) return std::nullopt;
  return slope;
}

TravelSolution TravelSolver::rideHeight(Pose<double>* pose) const {
  TravelSolution at_design;
  Pose<double> p;
  if (!evaluate(0.0, at_design.travel, at_design.slope, &p)) {
    at_design.reach = reachOf(evaluate(0.0, p));
    if (at_design.reach == Reach::Ok) at_design.reach = Reach::TravelReverses;
    return at_design;
  }
  if (pose) *pose = p;
  if (std::abs(at_design.travel) <= kSolveTolerance) return at_design;
  // With the rack displaced the wheel sits a little off the ground at the design angle.
  return solve(0.0, at_design, -at_design.travel / at_design.slope, pose);  // (pose is overwritten)
}

TravelSolution TravelSolver::bindingBetween(double good, double bad) const {
  // Bisect for the assembly limit between the assemblable `good` and the unassemblable `bad`.
  struct Sample {
    double angle = 0.0, travel = 0.0, slope = 0.0;
  };
  Sample from{good};
  evaluate(good, from.travel, from.slope, nullptr);
  const Sample limit = locateBinding(
      from, bad, 200, [](const Sample& s) { return s.angle; },
      [&](const Sample&, double mid, Sample& m) {
        m.angle = mid;
        return evaluate(mid, m.travel, m.slope, nullptr);
      },
      sameAngle, &bad);
  Pose<double> pose;
  Reach reach = reachOf(evaluate(bad, pose));
  if (reach == Reach::Ok) reach = Reach::TravelReverses;  // non-finite travel at the limit
  return {reach, limit.angle, limit.slope, limit.travel};
}

TravelSolution TravelSolver::extremeBetween(double before, double after, double slope_sign) const {
  // Bisect on the sign of the exact slope for the angle where the travel peaks.
  const double peak = locateBinding(
      before, after, 200, [](double a) { return a; },
      [&](double, double mid, double& out) {
        out = mid;
        const std::optional<double> s = exactSlope(mid);
        return s && *s * slope_sign > 0.0;
      },
      sameAngle);
  double h = 0.0, slope = 0.0;
  evaluate(peak, h, slope, nullptr);
  return {Reach::TravelReverses, peak, slope, h};
}

TravelSolution TravelSolver::solve(double target, const TravelSolution& from, double guess, Pose<double>* pose,
                                   PoseRates<double>* rates) const {
  if (std::abs(from.travel - target) <= kSolveTolerance) {
    double h, slope;
    if (!evaluate(from.angle, h, slope, pose, rates)) return from;
    return {Reach::Ok, from.angle, slope, h};  // with the exact slope
  }
  const double direction = target >= from.travel ? 1.0 : -1.0;  // travel must rise (+1) or fall
  const double slope_sign = from.slope >= 0.0 ? 1.0 : -1.0;
  const double forward = direction * slope_sign;                 // the way the angle must go

  // Safeguarded Newton, moving the angle monotonically away from `from` in steps of at most
  // kMaxAngleStep. `good` is the farthest assembled angle short of the target; a step into
  // the unassemblable region is halved back toward it, and when the gap closes that is where
  // the linkage binds.
  double good = from.angle;
  std::optional<double> bad;
  auto clampStep = [&](double x) {
    double step = std::min(std::max((x - good) * forward, 0.0), kMaxAngleStep);
    if (bad) step = std::min(step, 0.5 * (*bad - good) * forward);
    return good + step * forward;
  };
  double x = clampStep(guess);
  Pose<double> local;
  Pose<double>& p = pose ? *pose : local;
  for (int iteration = 0; iteration < 400; ++iteration) {
    // The first step from a predicted guess is a trial (it never moves `good`): it needs only
    // the travel, so the spring linkage is solved only if it lands on the target (a strut's
    // prediction lands there: the trial is then the solution).
    const bool trial = iteration == 0 && from.slope * slope_sign > 0.0;
    // Later steps are from the step before (poseNear: a strut turns its arm's cosine and sine).
    const Inputs<double> at{x, rack_};
    Assembly assembled = iteration == 0 ? poseAt(corner_, at, p, trial ? PoseParts::Wheel : PoseParts::All) : poseNear(corner_, at, p);
    if (trial && assembled == Assembly::Ok && std::abs(p.travel - target) <= kSolveTolerance) assembled = completePose(corner_, p);
    if (assembled != Assembly::Ok || !std::isfinite(p.travel)) {
      bad = x;
      if (sameAngle(*bad, good)) return bindingBetween(good, *bad);
      x = 0.5 * (good + *bad);
      continue;
    }
    const double h = p.travel;
    const double residual = h - target;
    // The first step from a predicted guess uses the caller's slope (a prediction near the
    // target, good to ~1e-5): one Newton step from the guess then lands within the tolerance,
    // and the exact slope (a velocity analysis) is computed only at the solution.
    // Only exact evaluations move the safe point `good` or test for the travel's extreme.
    const bool exact = iteration > 0 || std::abs(residual) <= kSolveTolerance || !(from.slope * slope_sign > 0.0);
    double slope = from.slope;
    if (exact) {
      PoseRates<double> local_rates;
      PoseRates<double>& r = rates ? *rates : local_rates;  // written where the caller reads them
      r = armRates(corner_, p);
      slope = travelRate(corner_, p, r);
      if (!std::isfinite(slope)) slope = 0.0;
    }
    if (std::abs(residual) <= kSolveTolerance) return {Reach::Ok, x, slope, h};
    if (!exact) {
      x = clampStep(x - residual / slope);
      continue;
    }
    if (slope * slope_sign <= 0.0) {
      // The wheel has passed its highest (or lowest) point between `good` and x.
      const TravelSolution extreme = extremeBetween(good, x, slope_sign);
      if ((extreme.travel - target) * direction < -kSolveTolerance) return extreme;
      x = 0.5 * (good + x);  // the target lies before the extreme: back off and retry
      continue;
    }
    if (residual * direction < 0.0) {  // still short of the target: advance the safe point
      good = x;
      x = clampStep(x - residual / slope);
    } else {
      x -= residual / slope;  // overshot: step back toward the target
      if ((x - good) * forward <= 0.0) x = 0.5 * (good + x + residual / slope);
    }
  }
  if (bad) return bindingBetween(good, *bad);
  double h = 0.0, slope = 0.0;
  evaluate(good, h, slope, nullptr);
  return {Reach::TravelReverses, good, slope, h};
}

}  // namespace slasim

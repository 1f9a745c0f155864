#include "slasim/travel_solver.hpp"

#include <algorithm>
#include <cmath>

namespace slasim {

namespace {

Reach reachOf(Assembly a) {
  switch (a) {
    case Assembly::UpperArmCannotReach: return Reach::UpperArmCannotReach;
    case Assembly::TieRodCannotReach: return Reach::TieRodCannotReach;
    case Assembly::Ok: break;
  }
  return Reach::Ok;
}

// Angles closer than this are the same angle.
bool sameAngle(double a, double b) { return std::abs(a - b) <= 1e-13 * (1.0 + std::abs(a)); }

}  // namespace

TravelSolver::TravelSolver(const Corner<double>& corner) : corner_(corner) {}

bool TravelSolver::evaluate(double angle, double& travel, Pose<double>* pose) const {
  Pose<double> local;
  Pose<double>& p = pose ? *pose : local;
  if (poseAtAngle(corner_, angle, p) != Assembly::Ok) return false;
  travel = p.travel;
  return std::isfinite(travel);
}

std::optional<double> TravelSolver::exactSlope(double angle) const {
  if (!corner_jet_) corner_jet_ = makeCorner(corner_.design.valuesAs<Jet1>());
  Pose<Jet1> pose;
  if (poseAtAngle(*corner_jet_, Jet1(angle, 0), pose) != Assembly::Ok) return std::nullopt;
  return pose.travel.v[0];
}

TravelSolution TravelSolver::rideHeight() const {
  // The design position always assembles (checkGeometry keeps it away from locked poses), so
  // a central difference of +-1e-7 rad is safe; it only seeds the sweep's first guesses.
  constexpr double kStep = 1e-7;
  double up = 0.0, down = 0.0;
  if (!evaluate(kStep, up) || !evaluate(-kStep, down)) return {Reach::Ok, 0.0, exactSlope(0.0).value_or(1.0), 0.0};
  return {Reach::Ok, 0.0, (up - down) / (2 * kStep), 0.0};
}

TravelSolution TravelSolver::bindingBetween(double good, double bad) const {
  // Bisect for the assembly limit between the assemblable `good` and the unassemblable `bad`.
  double h_good = 0.0;
  evaluate(good, h_good);
  for (int i = 0; i < 200 && !sameAngle(good, bad) ; ++i) {
    const double mid = 0.5 * (good + bad);
    double h;
    if (evaluate(mid, h)) {
      good = mid;
      h_good = h;
    } else {
      bad = mid;
    }
  }
  Pose<double> pose;
  Reach reach = reachOf(poseAtAngle(corner_, bad, pose));
  if (reach == Reach::Ok) reach = Reach::TravelReverses;  // non-finite travel at the limit
  return {reach, good, exactSlope(good).value_or(0.0), h_good};
}

TravelSolution TravelSolver::extremeBetween(double before, double after, double slope_sign) const {
  // Bisect on the sign of the exact slope for the angle where the travel peaks.
  for (int i = 0; i < 200 && !sameAngle(before, after); ++i) {
    const double mid = 0.5 * (before + after);
    const std::optional<double> s = exactSlope(mid);
    if (s && *s * slope_sign > 0.0) before = mid; else after = mid;
  }
  double h = 0.0;
  evaluate(before, h);
  return {Reach::TravelReverses, before, 0.0, h};
}

TravelSolution TravelSolver::solve(double target, const TravelSolution& from, double guess, Pose<double>* pose) const {
  if (std::abs(from.travel - target) <= kTolerance) {
    double h;
    evaluate(from.angle, h, pose);
    return from;
  }
  const double direction = target >= from.travel ? 1.0 : -1.0;  // travel must rise (+1) or fall
  const double slope_sign = from.slope >= 0.0 ? 1.0 : -1.0;
  const double forward = direction * slope_sign;                 // the way the angle must go

  // Safeguarded secant-Newton, moving the angle monotonically away from `from` in steps of at
  // most kMaxStep (the lower arm is a circle: an unbounded step could land on its far side).
  // `good` is the farthest assembled angle short of the target; a step into the unassemblable
  // region is halved back toward it, and when the gap closes that is where the linkage binds.
  constexpr double kMaxStep = 0.05;  // rad
  double good = from.angle, h_good = from.travel;
  std::optional<double> bad;
  auto clampStep = [&](double x) {
    double step = std::min(std::max((x - good) * forward, 0.0), kMaxStep);
    if (bad) step = std::min(step, 0.5 * (*bad - good) * forward);
    return good + step * forward;
  };
  double slope = from.slope;
  double x = clampStep(guess);
  std::optional<double> x_prev, h_prev;
  for (int iteration = 0; iteration < 400; ++iteration) {
    double h;
    if (!evaluate(x, h, pose)) {
      bad = x;
      if (sameAngle(*bad, good)) return bindingBetween(good, *bad);
      x = 0.5 * (good + *bad);
      x_prev.reset();
      continue;
    }
    if (x_prev && !sameAngle(x, *x_prev)) slope = (h - *h_prev) / (x - *x_prev);
    const double residual = h - target;
    if (std::abs(residual) <= kTolerance) return {Reach::Ok, x, slope, h};
    if (slope * slope_sign <= 0.0) {
      // Maybe the wheel has passed its highest (or lowest) point: check with the exact slope.
      const std::optional<double> exact = exactSlope(x);
      if (!exact || *exact * slope_sign <= 0.0) {
        TravelSolution extreme = extremeBetween(from.angle, x, slope_sign);
        if ((extreme.travel - target) * direction < -kTolerance) return extreme;
        x_prev.reset();
        x = 0.5 * (good + x);  // the target lies before the extreme: back off and retry
        continue;
      }
      slope = *exact;
    }
    x_prev = x;
    h_prev = h;
    if (residual * direction < 0.0) {  // still short of the target: advance the safe point
      good = x;
      h_good = h;
      x = clampStep(x - residual / slope);
    } else {
      x -= residual / slope;  // overshot: step back toward the target
    }
  }
  if (bad) return bindingBetween(good, *bad);
  return {Reach::TravelReverses, good, 0.0, h_good};
}

}  // namespace slasim

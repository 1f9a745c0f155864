#include "slasim/travel_solver.hpp"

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

template <typename U>
Corner<U> castCorner(const Corner<double>& c) {
  return makeCorner(c.design.valuesAs<U>());
}

}  // namespace

TravelSolver::TravelSolver(const Corner<double>& corner)
    : corner_(corner), corner_jet_(castCorner<Jet1>(corner)) {}

bool TravelSolver::evaluate(double angle, double& travel, double& slope) const {
  Pose<Jet1> pose;
  if (poseAtAngle(corner_jet_, Jet1(angle, 0), pose) != Assembly::Ok) return false;
  travel = pose.travel.a;
  slope = pose.travel.v[0];
  return std::isfinite(travel) && std::isfinite(slope);
}

TravelSolution TravelSolver::bindingBetween(double good, double bad) const {
  // Bisect for the assembly limit between the assemblable `good` and the unassemblable `bad`.
  double h_good = 0.0, slope_good = 0.0;
  evaluate(good, h_good, slope_good);
  for (int i = 0; i < 200 && std::abs(bad - good) > 1e-15 * (1.0 + std::abs(good)); ++i) {
    const double mid = 0.5 * (good + bad);
    double h, dh;
    if (evaluate(mid, h, dh)) {
      good = mid;
      h_good = h;
      slope_good = dh;
    } else {
      bad = mid;
    }
  }
  Pose<double> pose;
  TravelSolution s;
  s.reach = reachOf(poseAtAngle(corner_, bad, pose));
  if (s.reach == Reach::Ok) s.reach = Reach::TravelReverses;  // non-finite travel at the limit
  s.angle = good;
  s.slope = slope_good;
  s.travel = h_good;
  return s;
}

TravelSolution TravelSolver::solve(double target, double from, double guess) const {
  double h_from = 0.0, slope_from = 0.0;
  if (!evaluate(from, h_from, slope_from)) return bindingBetween(0.0, from);
  const double direction = target >= h_from ? 1.0 : -1.0;
  const double slope_sign = slope_from >= 0.0 ? 1.0 : -1.0;

  // Safeguarded Newton: `good` is an assemblable angle short of the target, `bad` (when set)
  // an unassemblable one beyond it; a step into the unassemblable region is halved back.
  double good = from, h_good = h_from;
  std::optional<double> bad;
  double x = guess;
  for (int iteration = 0; iteration < 200; ++iteration) {
    double h, dh;
    if (!evaluate(x, h, dh)) {
      bad = x;
      if (std::abs(*bad - good) <= 1e-13 * (1.0 + std::abs(good))) return bindingBetween(good, *bad);
      x = 0.5 * (good + *bad);
      continue;
    }
    const double residual = h - target;
    if (std::abs(residual) <= kTolerance) return {Reach::Ok, x, dh, h};
    if (dh * slope_sign <= 0.0) {
      // The wheel has passed its highest (or lowest) point: the target is beyond its reach.
      return {Reach::TravelReverses, good, 0.0, h_good};
    }
    if ((target - h) * direction > 0.0) {
      good = x;
      h_good = h;
    }
    x -= residual / dh;
  }
  if (bad) return bindingBetween(good, *bad);
  return {Reach::TravelReverses, good, 0.0, h_good};
}

}  // namespace slasim

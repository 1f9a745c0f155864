// Putting a pose at an exact wheel travel.
//
// Travel is a smooth function h(angle) of the lower-arm angle but has no closed-form inverse,
// so the angle for a travel is found by safeguarded Newton iteration in double (derivative by
// a one-component Jet), to 1e-11 of the length unit. For derivative-carrying scalars
// (ceres::Jet) one Newton step in T from the converged angle then gives the exact derivatives
// of the pose with respect to the hard points by the implicit-function rule.
#pragma once

#include <optional>

#include <ceres/jet.h>

#include "slasim/jet.hpp"
#include "slasim/pose.hpp"

namespace slasim {

// Why a travel cannot be reached in a direction.
enum class Reach {
  Ok,
  UpperArmCannotReach,
  TieRodCannotReach,
  TravelReverses,  // the wheel stops rising (or falling) before the asked travel
};

struct TravelSolution {
  Reach reach = Reach::Ok;
  double angle = 0.0;   // lower-arm angle of the solution (or of the binding limit)
  double slope = 0.0;   // d travel / d angle there
  double travel = 0.0;  // the travel reached: the target when Ok, the binding travel otherwise
};

class TravelSolver {
 public:
  explicit TravelSolver(const Corner<double>& corner);

  // The angle at which travel == target. `from` is an assemblable angle whose travel lies
  // between 0 and the target (the previous sweep position); `guess` is where Newton starts.
  TravelSolution solve(double target, double from, double guess) const;

  static constexpr double kTolerance = 1e-11;  // on travel, in the design's length unit

 private:
  using Jet1 = ceres::Jet<double, 1>;
  bool evaluate(double angle, double& travel, double& slope) const;
  TravelSolution bindingBetween(double good, double bad) const;

  Corner<double> corner_;
  Corner<Jet1> corner_jet_;
};

// The pose at exactly `target` travel for any scalar T, given the converged double solution.
template <typename T>
Assembly poseAtTravel(const Corner<T>& corner, const TravelSolution& solution, double target, Pose<T>& pose) {
  Pose<T> at_solution;
  const T angle0 = constant<T>(solution.angle);
  Assembly a = poseAtAngle(corner, angle0, at_solution);
  if (a != Assembly::Ok) return a;
  // Value correction ~1e-16; derivative parts = -(d travel / d hard points) / (d travel / d angle).
  const T angle = angle0 - (at_solution.travel - constant<T>(target)) / constant<T>(solution.slope);
  return poseAtAngle(corner, angle, pose);
}

}  // namespace slasim

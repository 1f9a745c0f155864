// Putting a pose at an exact wheel travel.
//
// Travel is a smooth function h(angle) of the lower-arm angle with no closed-form inverse, so
// the angle for a travel is found by a safeguarded secant-Newton iteration in double, to
// kTolerance of the length unit. For derivative-carrying scalars (ceres::Jet) one Newton step
// in T from the converged angle, with the exact slope dh/dangle, then gives the exact
// derivatives of the pose with respect to the hard points by the implicit-function rule.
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
  double slope = 0.0;   // d travel / d angle there: a secant estimate, good to ~1e-6 (see exactSlope)
  double travel = 0.0;  // the travel reached: the target when Ok, the binding travel otherwise
};

// Holds the corner by value and caches a Jet copy on first use of exactSlope(): use one
// solver per thread.
class TravelSolver {
 public:
  explicit TravelSolver(const Corner<double>& corner);

  // The angle at which travel == target, moving away from `from` (an assembled solution whose
  // travel lies short of the target: the previous sweep position) and starting at `guess`.
  // When `pose` is given it receives the solved pose.
  TravelSolution solve(double target, const TravelSolution& from, double guess, Pose<double>* pose = nullptr) const;

  // The solution at ride height (angle 0, travel 0, slope by a central difference).
  TravelSolution rideHeight() const;

  // Exact d travel / d angle (one-component Jet); empty where the linkage does not assemble.
  std::optional<double> exactSlope(double angle) const;

  static constexpr double kTolerance = 1e-11;  // on travel, in the design's length unit

 private:
  using Jet1 = ceres::Jet<double, 1>;
  bool evaluate(double angle, double& travel, Pose<double>* pose = nullptr) const;
  TravelSolution bindingBetween(double good, double bad) const;
  TravelSolution extremeBetween(double before, double after, double slope_sign) const;

  Corner<double> corner_;
  mutable std::optional<Corner<Jet1>> corner_jet_;  // built on first use of exactSlope()
};

// The pose at exactly `target` travel for any scalar T, from the converged double `angle` and
// the exact slope there (TravelSolver::exactSlope).
template <typename T>
Assembly poseAtTravel(const Corner<T>& corner, double angle, double exact_slope, double target, Pose<T>& pose) {
  Pose<T> at_solution;
  const T angle0 = constant<T>(angle);
  const Assembly a = poseAtAngle(corner, angle0, at_solution);
  if (a != Assembly::Ok) return a;
  // Value correction ~1e-12; derivative parts = -(d travel / d hard points) / (d travel / d angle).
  const T corrected = angle0 - (at_solution.travel - constant<T>(target)) / constant<T>(exact_slope);
  return poseAtAngle(corner, corrected, pose);
}

}  // namespace slasim

// Putting a pose at an exact wheel travel, with the rack held.
//
// Travel is a smooth function h(angle) of the lower-arm angle with no closed-form inverse, so
// the angle for a travel is found by a safeguarded Newton iteration in double, with the exact
// slope dh/dangle from the velocity analysis (rates.hpp), to kSolveTolerance of the length
// unit. For derivative-carrying scalars (ceres::Jet) one Newton step in T from the converged
// angle then gives the exact derivatives of the pose with respect to the hard points by the
// implicit-function rule (poseAtTravel below).
#pragma once

#include <optional>

#include "slasim/rates.hpp"

namespace slasim {

// Why a travel cannot be reached in a direction.
enum class Reach {
  Ok,
  UpperArmCannotReach,
  TieRodCannotReach,
  RodCannotReach,
  DropLinkCannotReach,
  StrutCannotReach,
  TravelReverses,  // the wheel stops rising (or falling) before the asked travel
  SpringOverCentre,  // the spring's motion reverses: its line passes through the rocker's axis
};

Reach reachOf(Assembly a);

struct TravelSolution {
  Reach reach = Reach::Ok;
  double angle = 0.0;   // lower-arm angle of the solution (or of the binding limit)
  double slope = 0.0;   // d travel / d angle there, exact
  double travel = 0.0;  // the travel reached: the target when Ok, the binding travel otherwise
};

// Solves positions of `corner` (which must outlive the solver) at a fixed rack displacement.
class TravelSolver {
 public:
  explicit TravelSolver(const Corner<double>& corner, double rack = 0.0);

  // The angle at which travel == target, moving away from `from` (an assembled solution whose
  // travel lies short of the target: the previous sweep position) and starting at `guess`.
  // When `pose` is given it receives the solved pose, and `rates` its rates for a unit
  // lower-arm angle (armRates).
  TravelSolution solve(double target, const TravelSolution& from, double guess, Pose<double>* pose = nullptr,
                       PoseRates<double>* rates = nullptr) const;

  // The solution at ride height (travel 0): the design angle 0 with the rack centred, else
  // solved from it. reach != Ok when the rack position cannot be assembled there.
  TravelSolution rideHeight(Pose<double>* pose = nullptr) const;

  // Exact d travel / d angle; empty where the linkage does not assemble.
  std::optional<double> exactSlope(double angle) const;

  double rack() const { return rack_; }

 private:
  Assembly evaluate(double angle, Pose<double>& pose) const;
  bool evaluate(double angle, double& travel, double& slope, Pose<double>* pose, PoseRates<double>* rates = nullptr) const;
  TravelSolution bindingBetween(double good, double bad) const;
  TravelSolution extremeBetween(double before, double after, double slope_sign) const;

  const Corner<double>& corner_;
  double rack_;
};

// The pose at exactly `target` travel for any scalar T, from the converged double solution
// (angle and exact slope) at rack `rack`.
template <typename T>
Assembly poseAtTravel(const Corner<T>& corner, const TravelSolution& solution, double target, const T& rack, Pose<T>& pose) {
  Pose<T> at_solution;
  const T angle0 = constant<T>(solution.angle);
  const Assembly a = poseAt(corner, Inputs<T>{angle0, rack}, at_solution);
  if (a != Assembly::Ok) return a;
  // Value correction ~1e-12; derivative parts = -(d travel / d hard points) / (d travel / d angle).
  const T corrected = angle0 - (at_solution.travel - constant<T>(target)) / constant<T>(solution.slope);
  return poseAt(corner, Inputs<T>{corrected, rack}, pose);
}

}  // namespace slasim

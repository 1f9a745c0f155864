// The whole car's analysis: each axle's own analysis (heave, steer, roll of the axle), the
// vehicle values at ride height, and the body's motions (heave, pitch, roll, and the file's
// named schedules) with all four wheels solved on the ground at every position.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "slasim/analysis.hpp"
#include "slasim/body_motion.hpp"
#include "slasim/vehicle_values.hpp"

namespace slasim {

// What an axle's ride position gives the vehicle values, as its metrics and gains read: the
// double analysis fills it, and so do the objective's Jets (the vehicle's targets).
template <typename T>
struct AxleRide {
  T wheel_rate;                 // heave: wheel_rate at ride height
  T roll_travel;                // roll: d travel_left / d roll, per degree
  std::optional<T> bar_twist;   // roll: d bar_twist / d roll, deg/deg (with a bar)
  T roll_center_height;         // heave: kinematic_roll_center_height at ride height
  T half_track;                 // the ride-height contact point's x
  std::optional<T> anti_dive, anti_squat, anti_lift;
};

// The axle's contribution: its springs' roll stiffness 2 k_w (dtravel/dphi)^2 (180/pi), per degree with phi in degrees, and
// its bar's k_bar (dtwist/dphi)^2, as the axle's own summary computes them.
template <typename T>
AxleContribution<T> contribution(const AxleRide<T>& r, const Design& d) {
  AxleContribution<T> c;
  c.wheel_rate = r.wheel_rate;
  c.roll_stiffness = constant<T>(2.0 * kDegreesPerRadian) * r.wheel_rate * r.roll_travel * r.roll_travel;
  if (r.bar_twist && d.layout.actuation.bar_rate)
    c.roll_stiffness = c.roll_stiffness + constant<T>(*d.layout.actuation.bar_rate) * *r.bar_twist * *r.bar_twist;
  c.roll_center_height = r.roll_center_height;
  c.half_track = r.half_track;
  if (d.vehicle.axle == Axle::Front) c.anti = r.anti_dive;
  else {
    c.anti = r.anti_squat;
    c.anti_lift = r.anti_lift;
  }
  return c;
}

// Why a vehicle value cannot be worked out from an axle (its field in the axle's analysis).
struct AxleRideProblem {
  Axle axle;
  std::string what;
};

// The double AxleRide of an axle's analysis (which must hold its heave and roll), or the
// metric it lacks.
std::optional<AxleRideProblem> axleRide(const Design& d, const Analysis& a, AxleRide<double>& out);

struct WheelPosition {
  double travel = 0.0;  // the wheel's travel relative to the body (its axle's section-3 travel)
  double angle = 0.0;   // the solved lower-arm angle
  Metrics<double> metrics;  // its corner's heave metrics at that pose (the left-hand model's)
};

struct BodyPosition {
  double at = 0.0;  // the motion's value (heave, pitch or roll), or the step's index in a schedule
  BodyStep step;
  std::array<WheelPosition, 4> wheels;  // kWheels order
};

// The position a motion could not reach, and why.
struct BodyLimit {
  BodyStep step;
  Wheel wheel = Wheel::FrontLeft;
  Reach reach = Reach::Ok;
};

enum class BodyMotionKind { Heave, Pitch, Roll, Schedule };
inline constexpr std::array<std::string_view, 4> kBodyMotionNames = {"heave", "pitch", "roll", "schedule"};
constexpr std::string_view name(BodyMotionKind k) { return kBodyMotionNames[static_cast<int>(k)]; }

struct BodyMotionResult {
  BodyMotionKind kind = BodyMotionKind::Heave;
  std::string name;                     // "heave", "pitch", "roll", or the schedule's name
  std::vector<BodyPosition> positions;  // ascending for heave, pitch, roll; in order for a schedule
  std::optional<BodyLimit> limit;       // where a wheel could not reach the ground

  bool complete() const { return !limit; }
};

struct VehicleAnalysis {
  Analysis front, rear;
  std::optional<VehicleValues<double>> values;  // empty when an axle lacks a value they need (problem)
  std::optional<AxleRideProblem> problem;
  std::array<BodyMotionResult, 3> body;  // heave, pitch, roll
  std::vector<BodyMotionResult> motions; // the named schedules, by name (JSON objects keep no order)
};

// One motion of the body: the steps in order, each wheel solved from its solution at the step
// before (the ride position's for the first). `at` gives each position's reported value.
BodyMotionResult runBodySteps(const VehicleDesign& v, const Corner<double>& front, const Corner<double>& rear,
                              const std::vector<BodyStep>& steps, const std::vector<double>& at);

// A pure body motion: the kind's value from -half to +half in `steps` each way, solved outward
// from ride height; ends short at a binding (limit set).
BodyMotionResult runBodyMotion(const VehicleDesign& v, const Corner<double>& front, const Corner<double>& rear, BodyMotionKind kind,
                               double half, int steps);

// Every vehicle value, every axle's analysis and every body motion. The axles must have passed
// the design checks; an axle whose ride metrics are undefined leaves a problem (axleRide).
VehicleAnalysis analyzeVehicle(const VehicleDesign& v);

}  // namespace slasim

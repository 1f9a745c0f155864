// The metric registry: every quantity slasim reports, written once with its name, what kind
// of unit it has, the motions it belongs to and what a design needs for it. Readers (target
// names), writers (JSON keys, CSV columns), the console, the reports and the targets all take
// names and units from here. Adding a metric is one entry here plus its formula.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "slasim/frame.hpp"

namespace slasim {

// The motions a suspension is swept through. Each drives one variable and holds the rest.
enum class Motion {
  Heave,  // wheel travel, rack held: the corner alone
  Steer,  // rack displacement, each wheel's contact point held on the ride-height ground
  Roll,   // body roll angle, both wheels on one ground, equal and opposite travel
};
inline constexpr int kMotionCount = 3;

// The kind of unit a quantity has; its unit name follows from the design's length unit.
enum class Quantity {
  Angle,          // deg
  Length,         // in | mm
  Percent,        // %
  Ratio,          // length per length (in/in | mm/mm)
  AngleRatio,     // angle per angle (deg/deg)
  Stiffness,      // force per length (lbf/in | N/mm)
  RollStiffness,  // moment per degree (lbf·in/deg | N·mm/deg)
};

struct MotionInfo {
  std::string_view name;      // "heave", as in targets files
  std::string_view variable;  // "travel": the driven variable, its JSON key
  std::string_view label;     // "wheel travel", for people
  Quantity quantity;          // of the driven variable
};

inline constexpr std::array<MotionInfo, kMotionCount> kMotionInfo = {{
    {"heave", "travel", "wheel travel", Quantity::Length},
    {"steer", "rack", "rack travel", Quantity::Length},
    {"roll", "roll_angle", "roll angle", Quantity::Angle},
}};

constexpr const MotionInfo& info(Motion m) { return kMotionInfo[static_cast<int>(m)]; }
std::optional<Motion> motionFromName(std::string_view name);

// Bit masks of motions.
inline constexpr unsigned kHeave = 1u << static_cast<int>(Motion::Heave);
inline constexpr unsigned kSteer = 1u << static_cast<int>(Motion::Steer);
inline constexpr unsigned kRoll = 1u << static_cast<int>(Motion::Roll);
constexpr unsigned bitOf(Motion m) { return 1u << static_cast<int>(m); }

// What a design must have for a metric to apply.
enum class Needs {
  Nothing,
  AntiDive,     // a front axle with brakes
  AntiLift,     // a rear axle with brakes
  AntiSquat,    // a rear axle with drive
  Actuation,    // a spring linkage
  Rocker,       // a rod and rocker
  SpringRate,   // a spring rate
  Bar,          // an anti-roll bar
  CFactor,      // a steering block with c_factor
};

enum class Metric {
  // The corner (every heave position; the steered corner at every rack position).
  Camber,
  Toe,
  Caster,
  KingpinInclination,
  MechanicalTrail,
  ScrubRadius,
  SpindleLength,
  TrackChange,
  WheelbaseChange,
  FvsaLength,
  RollCenterHeight,  // heave, steer: the geometric roll centre; roll: the axle's roll centre
  KinematicRollCenterHeight,
  AntiDive,
  AntiLift,
  AntiSquat,
  // The spring linkage in heave.
  SpringLength,
  SpringTravel,
  RockerAngle,
  MotionRatio,
  WheelRate,
  // Steering.
  SteerLeft,
  SteerRight,
  MeanSteer,
  Ackermann,
  AckermannError,
  SteeringWheelAngle,
  SteeringRatio,
  // Roll of the axle.
  TravelLeft,
  TravelRight,
  CamberGroundLeft,
  CamberGroundRight,
  ToeLeft,
  ToeRight,
  RollCenterLateral,
  TrackChangeLeft,
  TrackChangeRight,
  SpringTravelLeft,
  SpringTravelRight,
  BarTwist,
};
inline constexpr int kMetricCount = 39;

struct MetricInfo {
  std::string_view name;   // as in files and on the command line
  std::string_view label;  // for people
  Quantity quantity;
  unsigned motions;        // bit mask of the motions that report it
  Needs needs;
};

inline constexpr unsigned kCornerMotions = kHeave | kSteer;

inline constexpr std::array<MetricInfo, kMetricCount> kMetricInfo = {{
    {"camber", "camber", Quantity::Angle, kCornerMotions, Needs::Nothing},
    {"toe", "toe", Quantity::Angle, kCornerMotions, Needs::Nothing},
    {"caster", "caster", Quantity::Angle, kCornerMotions, Needs::Nothing},
    {"kingpin_inclination", "kingpin inclination", Quantity::Angle, kCornerMotions, Needs::Nothing},
    {"mechanical_trail", "mechanical trail", Quantity::Length, kCornerMotions, Needs::Nothing},
    {"scrub_radius", "scrub radius", Quantity::Length, kCornerMotions, Needs::Nothing},
    {"spindle_length", "spindle length", Quantity::Length, kCornerMotions, Needs::Nothing},
    {"track_change", "track change", Quantity::Length, kCornerMotions, Needs::Nothing},
    {"wheelbase_change", "wheelbase change", Quantity::Length, kCornerMotions, Needs::Nothing},
    {"fvsa_length", "FVSA length", Quantity::Length, kCornerMotions, Needs::Nothing},
    {"roll_center_height", "roll centre height", Quantity::Length, kCornerMotions | kRoll, Needs::Nothing},
    {"kinematic_roll_center_height", "kinematic roll centre height", Quantity::Length, kCornerMotions, Needs::Nothing},
    {"anti_dive", "anti-dive", Quantity::Percent, kCornerMotions, Needs::AntiDive},
    {"anti_lift", "anti-lift", Quantity::Percent, kCornerMotions, Needs::AntiLift},
    {"anti_squat", "anti-squat", Quantity::Percent, kCornerMotions, Needs::AntiSquat},
    {"spring_length", "spring length", Quantity::Length, kHeave, Needs::Actuation},
    {"spring_travel", "spring travel", Quantity::Length, kHeave, Needs::Actuation},
    {"rocker_angle", "rocker angle", Quantity::Angle, kHeave, Needs::Rocker},
    {"motion_ratio", "motion ratio", Quantity::Ratio, kHeave, Needs::Actuation},
    {"wheel_rate", "wheel rate", Quantity::Stiffness, kHeave, Needs::SpringRate},
    {"steer_left", "steer angle, left wheel", Quantity::Angle, kSteer, Needs::Nothing},
    {"steer_right", "steer angle, right wheel", Quantity::Angle, kSteer, Needs::Nothing},
    {"mean_steer", "mean steer angle", Quantity::Angle, kSteer, Needs::Nothing},
    {"ackermann", "Ackermann", Quantity::Percent, kSteer, Needs::Nothing},
    {"ackermann_error", "Ackermann error", Quantity::Angle, kSteer, Needs::Nothing},
    {"steering_wheel_angle", "steering-wheel angle", Quantity::Angle, kSteer, Needs::CFactor},
    {"steering_ratio", "steering ratio", Quantity::AngleRatio, kSteer, Needs::CFactor},
    {"travel_left", "wheel travel, left", Quantity::Length, kRoll, Needs::Nothing},
    {"travel_right", "wheel travel, right", Quantity::Length, kRoll, Needs::Nothing},
    {"camber_ground_left", "camber to the ground, left", Quantity::Angle, kRoll, Needs::Nothing},
    {"camber_ground_right", "camber to the ground, right", Quantity::Angle, kRoll, Needs::Nothing},
    {"toe_left", "toe, left", Quantity::Angle, kRoll, Needs::Nothing},
    {"toe_right", "toe, right", Quantity::Angle, kRoll, Needs::Nothing},
    {"roll_center_lateral", "roll centre, lateral", Quantity::Length, kRoll, Needs::Nothing},
    {"track_change_left", "track change, left", Quantity::Length, kRoll, Needs::Nothing},
    {"track_change_right", "track change, right", Quantity::Length, kRoll, Needs::Nothing},
    {"spring_travel_left", "spring travel, left", Quantity::Length, kRoll, Needs::Actuation},
    {"spring_travel_right", "spring travel, right", Quantity::Length, kRoll, Needs::Actuation},
    {"bar_twist", "anti-roll bar twist", Quantity::Angle, kRoll, Needs::Bar},
}};

constexpr const MetricInfo& info(Metric m) { return kMetricInfo[static_cast<int>(m)]; }
constexpr bool belongsTo(Metric m, Motion motion) { return (info(m).motions & bitOf(motion)) != 0; }
std::optional<Metric> metricFromName(std::string_view name);

// The metrics of a motion, comma-separated, for messages.
std::string metricList(Motion motion);

// The unit of a quantity in a design's length unit: "deg", "in", "%", "in/in", "lbf/in", ...
std::string unitName(Quantity q, Units units);

// A second unit a designer reads a quantity in where the design's own makes awkward numbers
// (roll stiffness: 695.6 N·m/deg beside 695620 N·mm/deg, lbf·ft/deg beside lbf·in/deg): its
// name and the factor that takes a value into it. Empty for the other quantities.
struct CustomaryUnit {
  double factor;
  std::string_view name;
};
std::optional<CustomaryUnit> customaryUnit(Quantity q, Units units);

// The factor that takes a value of quantity q from one design unit to another (lengths, and
// forces with them: lbf with inches, N with millimetres).
double unitScale(Quantity q, Units from, Units to);

// Whether a quantity is a ratio of like units (its unit cancels).
constexpr bool isDimensionless(Quantity q) { return q == Quantity::Ratio || q == Quantity::AngleRatio; }

}  // namespace slasim

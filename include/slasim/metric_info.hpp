// The registry: every motion, metric and summary value slasim reports, each written once, in
// one table per kind, with its name, its words for people (label, short label, description with
// its sign convention), what kind of unit it has, the motions it belongs to and what a design
// needs for it. Readers (target names), writers (JSON keys, CSV columns), the console, the
// reports, the plots, the page (GET /api/metadata) and the targets all take names, words and
// units from here. Row i of each table is enum value i (static_asserts below). Adding a metric
// is its row here plus its formula; see docs/architecture.md for a motion.
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "slasim/frame.hpp"

namespace slasim {

struct Design;
struct Sweep;
template <typename T>
struct Corner;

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
inline constexpr int kQuantityCount = 7;
// Their names in GET /api/metadata.
inline constexpr std::array<std::string_view, kQuantityCount> kQuantityNames = {
    "angle", "length", "percent", "ratio", "angle_ratio", "stiffness", "roll_stiffness"};
constexpr std::string_view name(Quantity q) { return kQuantityNames[static_cast<int>(q)]; }

// Curve statistics: one number from a metric's curve over a motion's sweep (statistics.hpp).
enum class Statistic { Static, Gain, Slope, MaxAbsChange, Min, Max };
inline constexpr int kStatisticCount = 6;
inline constexpr std::array<std::string_view, kStatisticCount> kStatisticNames = {
    "static", "gain", "slope", "max_abs_change", "min", "max"};
constexpr std::string_view name(Statistic s) { return kStatisticNames[static_cast<int>(s)]; }

// ---- motions ----------------------------------------------------------------------------------

// A motion's range in a design: its variable from -half to +half in `steps` equal steps each way.
struct MotionRange {
  double half = 0.0;
  int steps = 0;
};

// What each position of a motion's sweep writes in `analyze --json` besides its metrics.
inline constexpr unsigned kWritesInstantCentres = 1u;  // "fvic", "svic"
inline constexpr unsigned kWritesPoints = 2u;          // "points": the design's corner's moving points

// Each motion's settings and sweep (src/core/sweep.cpp, beside the sweep), named in its registry row.
namespace motion_rows {
std::optional<MotionRange> heaveRange(const Design& d);
std::optional<MotionRange> steerRange(const Design& d);
std::optional<MotionRange> rollRange(const Design& d);
Sweep heaveSweep(const Corner<double>& corner, const Design& d, double rack);
Sweep steerSweep(const Corner<double>& corner, const Design& d, double rack);
Sweep rollSweep(const Corner<double>& corner, const Design& d, double rack);
}  // namespace motion_rows

struct MotionInfo {
  Motion motion;
  std::string_view name;      // "heave", as in targets files and statistic names
  std::string_view variable;  // "travel": the driven variable, its JSON key and CSV column
  std::string_view label;     // "wheel travel", for people
  Quantity quantity;          // of the driven variable
  std::string_view axis;      // the plots' axis of the variable, with its sign: "wheel travel, + jounce"
  std::string_view zero;      // what its value 0 is: "ride height"
  std::string_view range_field;  // the design-file field of its range, named when the motion binds
  std::string_view json_key;  // its sweep in `analyze --json`: "sweep", "steer", "roll"
  unsigned writes;            // kWrites* of each of its positions there
  bool both_wheels;           // its sweep solves both wheels (the design's corner is the right one of a right-hand design)
  // Its range in a design, empty when the design does not have the motion (steer without a
  // steering block); its sweep of a corner (`rack` is held in heave).
  std::optional<MotionRange> (*range)(const Design& d);
  Sweep (*sweep)(const Corner<double>& corner, const Design& d, double rack);
  // Its section in the console (analyze): the title and the line at the sweep's last position.
  // {half} its range, {unit} its variable's unit, {positions}, {at} the last position, {length}
  // the design's length unit, {metric} or {metric:D} a metric there to D decimals (3 unless D).
  // Empty: no section (heave's console tables are its own).
  std::string_view console_title;
  std::string_view console_end;
  // A position in words, for the messages of a motion that binds: {at} the value (signed, 3
  // decimals), {unit} its unit, {direction} the first of `directions` at or above 0, else the
  // second ("+15.600 mm of jounce").
  std::string_view position;
  std::array<std::string_view, 2> directions;
  std::string_view example_metric;  // named in messages that show the statistic syntax
  std::string_view csv_option;      // analyze's option writing its sweep as CSV
};

inline constexpr std::array<MotionInfo, kMotionCount> kMotionInfo = {{
    {Motion::Heave, "heave", "travel", "wheel travel", Quantity::Length, "wheel travel, + jounce", "ride height",
     "analysis.travel", "sweep", kWritesInstantCentres | kWritesPoints, false, motion_rows::heaveRange,
     motion_rows::heaveSweep, "", "", "{at} {unit} of {direction}", {"jounce", "rebound"}, "camber", "--csv"},
    {Motion::Steer, "steer", "rack", "rack travel", Quantity::Length, "rack, + toward the left", "rack centred",
     "steering.rack_travel", "steer", kWritesPoints, true, motion_rows::steerRange, motion_rows::steerSweep,
     "Steering (rack ±{half} {unit} in {positions} positions, each wheel on the ride-height ground)",
     "at rack {at} {unit}: steer {steer_left:2} (left) {steer_right:2} (right) deg, camber {camber} deg, caster {caster} deg",
     "rack {at} {unit}", {}, "mean_steer", "--steer-csv"},
    {Motion::Roll, "roll", "roll_angle", "roll angle", Quantity::Angle, "roll angle, + left side up", "no roll",
     "analysis.roll", "roll", 0u, true, motion_rows::rollRange, motion_rows::rollSweep,
     "Roll of the axle (±{half} {unit} in {positions} positions; both wheels on the ground, equal and opposite travel)",
     "at {at} {unit}: camber to the ground {camber_ground_left} (left) {camber_ground_right} (right) deg, toe {toe_left} / "
     "{toe_right} deg, roll centre ({roll_center_lateral}, {roll_center_height}) {length}",
     "{at} {unit} of roll", {}, "camber_ground_left", "--roll-csv"},
}};

constexpr const MotionInfo& info(Motion m) { return kMotionInfo[static_cast<int>(m)]; }
std::optional<Motion> motionFromName(std::string_view name);
std::string motionList();                    // "heave, steer, roll"
std::vector<std::string_view> motionNames();  // in registry order
// A position of a motion in its words (its row's `position`): "+15.600 mm of jounce".
std::string describePosition(Motion motion, double at, Units units);

// Bit masks of motions.
inline constexpr unsigned kHeave = 1u << static_cast<int>(Motion::Heave);
inline constexpr unsigned kSteer = 1u << static_cast<int>(Motion::Steer);
inline constexpr unsigned kRoll = 1u << static_cast<int>(Motion::Roll);
constexpr unsigned bitOf(Motion m) { return 1u << static_cast<int>(m); }

// ---- metrics ----------------------------------------------------------------------------------

// What a design must have for a metric (or a summary value) to apply.
enum class Needs {
  Nothing,
  AntiDive,     // a front axle with brakes
  AntiLift,     // a rear axle with brakes
  AntiSquat,    // a rear axle with drive
  Actuation,    // a spring linkage
  Rocker,       // a rod and rocker
  SpringRate,   // a spring rate
  Bar,          // an anti-roll bar
  BarRate,      // an anti-roll bar with a rate
  CFactor,      // a steering block with c_factor
  Strut,        // a MacPherson strut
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
  // The corner in the tyre's own axes and in the front view (heave and steer), beside their
  // chassis-axis twins mechanical_trail, scrub_radius and camber, which they equal at zero toe.
  MechanicalTrailWheel,
  ScrubRadiusWheel,
  CamberFrontView,
  // A MacPherson strut's length and travel (heave and steer).
  StrutLength,
  StrutTravel,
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
  StrutTravelLeft,
  StrutTravelRight,
  SpringTravelLeft,
  SpringTravelRight,
  BarTwist,
};
inline constexpr int kMetricCount = 46;

// A set of metrics: what a caller reads of a position, so that the metric code can skip the rest
// (under Jets each metric costs its derivatives too). Every metric unless narrowed.
class MetricSet {
 public:
  constexpr MetricSet() = default;
  static constexpr MetricSet none() { return MetricSet(0); }
  constexpr bool has(Metric m) const { return (bits_ >> static_cast<int>(m)) & 1u; }
  constexpr bool hasAny(std::initializer_list<Metric> ms) const {
    for (Metric m : ms)
      if (has(m)) return true;
    return false;
  }
  constexpr bool empty() const { return bits_ == 0; }
  constexpr MetricSet& add(Metric m) {
    bits_ |= std::uint64_t{1} << static_cast<int>(m);
    return *this;
  }

 private:
  constexpr explicit MetricSet(std::uint64_t bits) : bits_(bits) {}
  std::uint64_t bits_ = ~std::uint64_t{0};
};
static_assert(kMetricCount <= 64, "a MetricSet holds each metric in one bit of 64");

// Where the console and the plots word a metric other than by its label (empty: the label).
struct MetricWording {
  std::string_view static_label;  // its row in the console's static values: "caster angle"
  std::string_view gain_label;    // its heave gain in the console: "bump steer (toe gain)"; empty: the summary's label
  std::string_view heave_title;   // its heave curve's title: "toe (bump steer)"
};

struct MetricInfo {
  Metric metric;
  std::string_view name;         // as in files and on the command line
  std::string_view label;        // for people: the reports, the plots' axes, the page
  std::string_view short_label;  // column heads (the console's sweep table): "KPI"; empty: the name
  Quantity quantity;
  unsigned motions;              // bit mask of the motions that report it
  Needs needs;
  std::string_view description;  // one sentence: what it is and which sign is which (docs/metrics.md)
  MetricWording wording;
};

inline constexpr unsigned kCornerMotions = kHeave | kSteer;

inline constexpr std::array<MetricInfo, kMetricCount> kMetricInfo = {{
    {Metric::Camber, "camber", "camber", "", Quantity::Angle, kCornerMotions, Needs::Nothing,
     "The wheel plane's inclination from vertical, −asin(s_y): positive when the top of the wheel leans outboard.", {}},
    {Metric::Toe, "toe", "toe", "", Quantity::Angle, kCornerMotions, Needs::Nothing,
     "The heading of the wheel plane's line on the ground, atan2(s_z, s_x): positive toe-in.",
     {"", "bump steer (toe gain)", "toe (bump steer)"}},
    {Metric::Caster, "caster", "caster", "", Quantity::Angle, kCornerMotions, Needs::Nothing,
     "The side-view angle of the steering axis from vertical: positive with the top of the axis rearward.",
     {"caster angle", "", ""}},
    {Metric::KingpinInclination, "kingpin_inclination", "kingpin inclination", "KPI", Quantity::Angle, kCornerMotions,
     Needs::Nothing, "The front-view angle of the steering axis from vertical: positive with the top of the axis inboard.", {}},
    {Metric::MechanicalTrail, "mechanical_trail", "mechanical trail", "trail", Quantity::Length, kCornerMotions, Needs::Nothing,
     "How far ahead of the contact point the steering axis meets the ground, G_z − C_z: positive ahead.", {}},
    {Metric::ScrubRadius, "scrub_radius", "scrub radius", "scrub", Quantity::Length, kCornerMotions, Needs::Nothing,
     "How far the contact point lies outboard of where the steering axis meets the ground, C_x − G_x: positive outboard.", {}},
    {Metric::SpindleLength, "spindle_length", "spindle length", "", Quantity::Length, kCornerMotions, Needs::Nothing,
     "The wheel centre's lateral distance from the steering axis at its height: positive outboard of the axis, negative "
     "when the wheel centre sits inboard of it.",
     {}},
    {Metric::TrackChange, "track_change", "track change", "", Quantity::Length, kCornerMotions, Needs::Nothing,
     "The change of track with both sides alike, 2·(C_x − C_x,ride): positive wider.", {}},
    {Metric::WheelbaseChange, "wheelbase_change", "wheelbase change", "", Quantity::Length, kCornerMotions, Needs::Nothing,
     "The fore–aft movement of the wheel centre from ride height, W_z − W_z,ride: positive forward.", {}},
    {Metric::FvsaLength, "fvsa_length", "FVSA length", "", Quantity::Length, kCornerMotions, Needs::Nothing,
     "The front-view swing-arm length, C_x − FVIC_x: positive with the instant centre inboard of the contact point, null "
     "with it at infinity.",
     {}},
    {Metric::RollCenterHeight, "roll_center_height", "roll centre height", "RCH", Quantity::Length, kCornerMotions | kRoll,
     Needs::Nothing,
     "In heave and steer the geometric roll centre, where the force line from the contact point toward the front-view "
     "instant centre crosses the centreline, above the contact point; in roll the axle's roll centre's distance from the "
     "rolled ground: positive above the ground.",
     {"roll centre height (geometric)", "", ""}},
    {Metric::KinematicRollCenterHeight, "kinematic_roll_center_height", "kinematic roll centre height", "kin. RCH",
     Quantity::Length, kCornerMotions, Needs::Nothing,
     "The roll centre from the velocity v of the knuckle's point at the contact point as the suspension heaves (rack "
     "held), C_x·v_x / v_y: positive above the ground.",
     {"roll centre height (kinematic)", "kinematic roll centre gain", ""}},
    {Metric::AntiDive, "anti_dive", "anti-dive", "", Quantity::Percent, kCornerMotions, Needs::AntiDive,
     "A braked front axle's tan θ_b × brake_bias_front × wheelbase / cg_height: positive with the side-view instant centre "
     "above the reference point, behind the wheel.",
     {}},
    {Metric::AntiLift, "anti_lift", "anti-lift", "", Quantity::Percent, kCornerMotions, Needs::AntiLift,
     "A braked rear axle's tan θ_b × (100 − brake_bias_front) × wheelbase / cg_height: positive with the side-view instant "
     "centre above the reference point, ahead of the wheel.",
     {}},
    {Metric::AntiSquat, "anti_squat", "anti-squat", "", Quantity::Percent, kCornerMotions, Needs::AntiSquat,
     "A driven rear axle's tan θ_d × 100 × wheelbase / cg_height: positive with the side-view instant centre above the "
     "reference point, ahead of the wheel.",
     {}},
    {Metric::MechanicalTrailWheel, "mechanical_trail_wheel", "mechanical trail, wheel axes", "trail (wheel)",
     Quantity::Length, kCornerMotions, Needs::Nothing,
     "The trail along the tyre's heading h = (−s_z, 0, s_x)/√(s_x² + s_z²), the wheel plane's line on the ground, "
     "(G − C)·h: positive with the steering axis meeting the ground ahead of the contact point.",
     {}},
    {Metric::ScrubRadiusWheel, "scrub_radius_wheel", "scrub radius, wheel axes", "scrub (wheel)", Quantity::Length,
     kCornerMotions, Needs::Nothing,
     "The scrub radius along the tyre's lateral axis on the ground l = (s_x, 0, s_z)/√(s_x² + s_z²), (C − G)·l: "
     "positive with the contact point outboard of where the steering axis meets the ground.",
     {}},
    {Metric::CamberFrontView, "camber_front_view", "camber, front view", "camber (FV)", Quantity::Angle,
     kCornerMotions, Needs::Nothing,
     "The front-view angle from vertical of the wheel plane's trace on the plane z = const, atan2(−s_y, s_x): positive "
     "when the top of the wheel leans outboard.",
     {}},
    {Metric::StrutLength, "strut_length", "strut length", "", Quantity::Length, kCornerMotions, Needs::Strut,
     "A MacPherson strut's length, from strut_top to strut_lower along its axis.", {}},
    {Metric::StrutTravel, "strut_travel", "strut travel", "", Quantity::Length, kCornerMotions, Needs::Strut,
     "The strut's length at ride height less its current length: positive in compression.", {}},
    {Metric::SpringLength, "spring_length", "spring length", "", Quantity::Length, kHeave, Needs::Actuation,
     "The distance between the spring's moving end and spring.chassis.", {}},
    {Metric::SpringTravel, "spring_travel", "spring travel", "", Quantity::Length, kHeave, Needs::Actuation,
     "The spring's length at ride height less its current length: positive in compression.", {}},
    {Metric::RockerAngle, "rocker_angle", "rocker angle", "", Quantity::Angle, kHeave, Needs::Rocker,
     "The rocker's turn from the design position, positive right-handed about rocker.axis[0] → axis[1].", {}},
    {Metric::MotionRatio, "motion_ratio", "motion ratio", "MR", Quantity::Ratio, kHeave, Needs::Actuation,
     "Spring travel per wheel travel, d(spring_travel)/d(travel), exact: positive when the spring compresses in jounce.",
     {"", "motion ratio gain (progression)", ""}},
    {Metric::WheelRate, "wheel_rate", "wheel rate", "", Quantity::Stiffness, kHeave, Needs::SpringRate,
     "The wheel's force per travel by virtual work, rate × MR² + spring force × dMR/d(travel): positive when the spring "
     "resists jounce.",
     {}},
    {Metric::SteerLeft, "steer_left", "steer angle, left wheel", "", Quantity::Angle, kSteer, Needs::Nothing,
     "The left wheel's steer, −(toe_left − static toe): positive when its front turns left.", {}},
    {Metric::SteerRight, "steer_right", "steer angle, right wheel", "", Quantity::Angle, kSteer, Needs::Nothing,
     "The right wheel's steer, toe_right − static toe: positive when its front turns left.", {}},
    {Metric::MeanSteer, "mean_steer", "mean steer angle", "", Quantity::Angle, kSteer, Needs::Nothing,
     "The mean of the two wheels' steer angles: positive in a left turn.", {}},
    {Metric::Ackermann, "ackermann", "Ackermann", "", Quantity::Percent, kSteer, Needs::Nothing,
     "100·(δ_i − δ_o)/(δ_i − δ_o,ideal): 100 % ideal Ackermann, 0 % parallel steer, negative anti-Ackermann; null at zero "
     "steer.",
     {}},
    {Metric::AckermannError, "ackermann_error", "Ackermann error", "", Quantity::Angle, kSteer, Needs::Nothing,
     "The outer wheel's steer less ideal Ackermann's, δ_o − δ_o,ideal: positive when it steers more than ideal; null at "
     "zero steer.",
     {}},
    {Metric::SteeringWheelAngle, "steering_wheel_angle", "steering-wheel angle", "", Quantity::Angle, kSteer, Needs::CFactor,
     "±360° · rack / c_factor: positive in a left turn.", {}},
    {Metric::SteeringRatio, "steering_ratio", "steering ratio", "", Quantity::AngleRatio, kSteer, Needs::CFactor,
     "d(steering_wheel_angle)/d(mean_steer) at that rack position, exact: positive.", {}},
    {Metric::TravelLeft, "travel_left", "wheel travel, left", "", Quantity::Length, kRoll, Needs::Nothing,
     "The left wheel's travel relative to the body: positive in jounce.", {}},
    {Metric::TravelRight, "travel_right", "wheel travel, right", "", Quantity::Length, kRoll, Needs::Nothing,
     "The right wheel's travel relative to the body: positive in jounce.", {}},
    {Metric::CamberGroundLeft, "camber_ground_left", "camber to the ground, left", "", Quantity::Angle, kRoll, Needs::Nothing,
     "The left wheel plane's inclination from the ground's normal, −asin(s_w·n): negative with the top toward the "
     "centreline.",
     {}},
    {Metric::CamberGroundRight, "camber_ground_right", "camber to the ground, right", "", Quantity::Angle, kRoll,
     Needs::Nothing,
     "The right wheel plane's inclination from the ground's normal: negative with the top toward the centreline.", {}},
    {Metric::ToeLeft, "toe_left", "toe, left", "", Quantity::Angle, kRoll, Needs::Nothing,
     "The left wheel's toe relative to the body: positive toe-in.", {}},
    {Metric::ToeRight, "toe_right", "toe, right", "", Quantity::Angle, kRoll, Needs::Nothing,
     "The right wheel's toe relative to the body: positive toe-in.", {}},
    {Metric::RollCenterLateral, "roll_center_lateral", "roll centre, lateral", "", Quantity::Length, kRoll, Needs::Nothing,
     "The body x of the axle's roll centre: positive toward the left wheel; null when the two force lines are parallel.",
     {}},
    {Metric::TrackChangeLeft, "track_change_left", "track change, left", "", Quantity::Length, kRoll, Needs::Nothing,
     "The left contact point's own lateral movement in body axes, C_x − C_x,ride: positive outboard.", {}},
    {Metric::TrackChangeRight, "track_change_right", "track change, right", "", Quantity::Length, kRoll, Needs::Nothing,
     "The right contact point's own lateral movement in body axes: positive outboard.", {}},
    {Metric::StrutTravelLeft, "strut_travel_left", "strut travel, left", "", Quantity::Length, kRoll, Needs::Strut,
     "The left strut's travel: positive in compression.", {}},
    {Metric::StrutTravelRight, "strut_travel_right", "strut travel, right", "", Quantity::Length, kRoll, Needs::Strut,
     "The right strut's travel: positive in compression.", {}},
    {Metric::SpringTravelLeft, "spring_travel_left", "spring travel, left", "", Quantity::Length, kRoll, Needs::Actuation,
     "The left spring's travel: positive in compression.", {}},
    {Metric::SpringTravelRight, "spring_travel_right", "spring travel, right", "", Quantity::Length, kRoll, Needs::Actuation,
     "The right spring's travel: positive in compression.", {}},
    {Metric::BarTwist, "bar_twist", "anti-roll bar twist", "", Quantity::Angle, kRoll, Needs::Bar,
     "β_left − β_right, each bar arm's turn from the design position right-handed about anti_roll_bar.axis[0] → axis[1]: "
     "zero in pure heave.",
     {}},
}};

constexpr const MetricInfo& info(Metric m) { return kMetricInfo[static_cast<int>(m)]; }
constexpr bool belongsTo(Metric m, Motion motion) { return (info(m).motions & bitOf(motion)) != 0; }
std::optional<Metric> metricFromName(std::string_view name);
// The short label of a metric: its own, or its name.
constexpr std::string_view shortLabel(Metric m) { return info(m).short_label.empty() ? info(m).name : info(m).short_label; }

// The metrics of a motion, comma-separated, for messages.
std::string metricList(Motion motion);

// ---- summary values ---------------------------------------------------------------------------

// The single numbers `analyze` reports beside the curves (the JSON's "summary"), in the order
// they are listed (and the console's sections of the motions follow).
enum class Summary {
  Gain,  // one per heave metric that applies: "<metric>_gain"
  ToeMaxAbsChange,
  CamberMaxAbsChange,
  RollCamber,
  RollSteer,
  RollCenterMigration,
  RollStiffnessSprings,
  RollStiffnessBar,
  AckermannFullLock,
  SteeringRatio,
};
inline constexpr int kSummaryCount = 10;

// How a summary value is computed from the analysis of its motion.
enum class Computed {
  Statistic,             // `statistic` of `metric` over the motion
  AtLastPosition,        // `metric` at the sweep's last position (the rack's end: full lock)
  SpringRollStiffness,   // 2 × heave wheel_rate × (d travel_left/dφ)² × 180/π: both wheels' springs, per degree
  BarRollStiffness,      // the bar's rate × (d bar_twist/dφ)²
};

struct SummaryInfo {
  Summary summary;
  std::string_view key;          // JSON key; in Gain's "{metric}" is each metric's name
  std::string_view label;        // for people (the reports, the page, compare); in Gain's "{metric}" is its label
  std::string_view short_label;  // the console's (Gain: the metric's wording.gain_label, else the label)
  Motion motion;                 // the motion it is of: present when the analysis has it (with positions)
  Computed computed;
  Metric metric;                 // the metric it is computed from (Gain: every heave metric that applies)
  Statistic statistic;
  std::optional<Quantity> quantity;  // its unit kind; empty: the unit of the statistic (statisticUnit)
  Needs needs;
  int decimals;                  // in the console
  std::string_view description;  // how it is computed and which way is more (docs/metrics.md)
};

inline constexpr std::array<SummaryInfo, kSummaryCount> kSummaryInfo = {{
    {Summary::Gain, "{metric}_gain", "{metric} gain", "", Motion::Heave, Computed::Statistic, Metric::Camber, Statistic::Gain,
     std::nullopt, Needs::Nothing, 3,
     "The heave gain of a metric at ride height, exact: farther from 0, the metric changes faster with travel, in its own "
     "sign."},
    {Summary::ToeMaxAbsChange, "toe_max_abs_change", "largest toe change over the travel", "largest toe change", Motion::Heave,
     Computed::Statistic, Metric::Toe, Statistic::MaxAbsChange, std::nullopt, Needs::Nothing, 3,
     "The largest |toe − static toe| over the heave sweep: larger, more change over the travel; 0, none."},
    {Summary::CamberMaxAbsChange, "camber_max_abs_change", "largest camber change over the travel", "largest camber change",
     Motion::Heave, Computed::Statistic, Metric::Camber, Statistic::MaxAbsChange, std::nullopt, Needs::Nothing, 3,
     "The largest |camber − static camber| over the heave sweep: larger, more change over the travel; 0, none."},
    {Summary::RollCamber, "roll_camber", "roll camber (camber to the ground per degree of roll)", "roll camber (to the ground)",
     Motion::Roll, Computed::Statistic, Metric::CamberGroundLeft, Statistic::Gain, std::nullopt, Needs::Nothing, 3,
     "d(camber_ground_left)/dφ at φ = 0: nearer 0, more camber recovery (−1 none, the wheel leans with the body; 0 it keeps "
     "its camber to the ground)."},
    {Summary::RollSteer, "roll_steer", "roll steer (left toe per degree of roll)", "roll steer (left toe)", Motion::Roll,
     Computed::Statistic, Metric::ToeLeft, Statistic::Gain, std::nullopt, Needs::Nothing, 3,
     "d(toe_left)/dφ at φ = 0: positive is roll understeer at a front axle and roll oversteer at a rear one (the left wheel "
     "is the inner one for φ > 0)."},
    {Summary::RollCenterMigration, "roll_center_migration", "roll-centre lateral migration", "roll centre lateral migration",
     Motion::Roll, Computed::Statistic, Metric::RollCenterLateral, Statistic::Gain, std::nullopt, Needs::Nothing, 3,
     "d(roll_center_lateral)/dφ at φ = 0: positive, the roll centre moves toward the raised (left, inner) wheel for φ > 0."},
    {Summary::RollStiffnessSprings, "roll_stiffness_springs", "roll stiffness of the springs", "roll stiffness, springs",
     Motion::Roll, Computed::SpringRollStiffness, Metric::TravelLeft, Statistic::Gain, Quantity::RollStiffness,
     Needs::SpringRate, 1,
     "2 × wheel_rate × (d travel_left/dφ)² × 180/π, the springs of both wheels per degree of roll: larger, stiffer."},
    {Summary::RollStiffnessBar, "roll_stiffness_bar", "roll stiffness of the anti-roll bar", "roll stiffness, anti-roll bar",
     Motion::Roll, Computed::BarRollStiffness, Metric::BarTwist, Statistic::Gain, Quantity::RollStiffness, Needs::BarRate, 1,
     "The bar's rate × (d bar_twist/dφ)², per degree of roll: larger, stiffer."},
    {Summary::AckermannFullLock, "ackermann_full_lock", "Ackermann at full lock", "Ackermann at full lock", Motion::Steer,
     Computed::AtLastPosition, Metric::Ackermann, Statistic::Static, std::nullopt, Needs::Nothing, 1,
     "ackermann at the rack's end: toward 100 %, more Ackermann (100 % ideal, 0 % parallel steer, below 0 anti-Ackermann)."},
    {Summary::SteeringRatio, "steering_ratio", "steering ratio at the centre", "steering ratio at the centre", Motion::Steer,
     Computed::Statistic, Metric::SteeringRatio, Statistic::Static, std::nullopt, Needs::CFactor, 2,
     "steering_ratio at rack 0: larger, slower steering, more steering-wheel angle per degree of road wheel."},
}};

constexpr const SummaryInfo& info(Summary s) { return kSummaryInfo[static_cast<int>(s)]; }

// ---- the tables' order ------------------------------------------------------------------------

namespace detail {
template <typename Table, typename Enum>
constexpr bool rowsInOrder(const Table& table, Enum Table::value_type::*id) {
  for (std::size_t i = 0; i < table.size(); ++i)
    if (static_cast<std::size_t>(table[i].*id) != i) return false;
  return true;
}
}  // namespace detail

static_assert(kMotionInfo.size() == kMotionCount && static_cast<int>(Motion::Roll) + 1 == kMotionCount, "one row per motion");
static_assert(kMetricInfo.size() == kMetricCount && static_cast<int>(Metric::BarTwist) + 1 == kMetricCount, "one row per metric");
static_assert(kSummaryInfo.size() == kSummaryCount && static_cast<int>(Summary::SteeringRatio) + 1 == kSummaryCount,
              "one row per summary value");
static_assert(kQuantityNames.size() == kQuantityCount && static_cast<int>(Quantity::RollStiffness) + 1 == kQuantityCount,
              "one name per quantity");
static_assert(detail::rowsInOrder(kMotionInfo, &MotionInfo::motion), "kMotionInfo[i] is Motion(i)");
static_assert(detail::rowsInOrder(kMetricInfo, &MetricInfo::metric), "kMetricInfo[i] is Metric(i)");
static_assert(detail::rowsInOrder(kSummaryInfo, &SummaryInfo::summary), "kSummaryInfo[i] is Summary(i)");

// ---- units ------------------------------------------------------------------------------------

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

// The decimals a value is written to at least in the tables of the console, the reports and the
// page (more when it is small): 2 for a percentage, 3 otherwise (and per unit of a motion).
constexpr int tableDecimals(std::optional<Quantity> q) { return q == Quantity::Percent ? 2 : 3; }

// Whether a quantity is a ratio of like units (its unit cancels).
constexpr bool isDimensionless(Quantity q) { return q == Quantity::Ratio || q == Quantity::AngleRatio; }

}  // namespace slasim

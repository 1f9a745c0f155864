// Design targets and the hard-point coordinates an optimisation may move.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "slasim/design.hpp"
#include "slasim/statistics.hpp"

namespace slasim {

// A point linked to a variable: it moves with the variable's point, keeping its offset.
struct Follower {
  HardPoint point;
  double offset;  // its coordinate minus the variable point's, in the design
};

// One free coordinate: axis `axis` (0 = x, 1 = y, 2 = z, slasim frame) of `point`, and of any
// linked points (both inner pivots of an arm raised together, say). A coordinate may belong to
// two variables, a group and itself alone ("raise both pivots, then tilt"): each moves it by
// its own displacement from the design, within its own bounds, and the two add.
struct Variable {
  HardPoint point;
  int axis = 0;
  double lower = 0.0;  // bounds of point's coordinate, slasim frame, design unit
  double upper = 0.0;
  std::string label;   // "upper_front_inner.y" or "upper_front_inner+upper_rear_inner.y" (file frame)
  std::vector<Follower> followers;

  double halfRange() const { return 0.5 * (upper - lower); }
};

// A variable's value (kept in the core's left-corner slasim frame) as the design file writes that
// coordinate: a right-hand corner's lateral coordinates are mirrored.
inline double inFileFrame(const Design& d, const Variable& v, double x) { return d.side == Side::Right && v.axis == 0 ? -x : x; }

// What a target on the loads in the members reads ("motion": "loads" in a targets file,
// docs/loads.md): one member's axial force (tension +; the spring's as `spring_force`,
// compression +) or its buckling safety factor, under one load case, over the sweep of that
// case's motion (heave unless the case names steer or roll).
enum class LoadQuantity { Force, BucklingSafetyFactor };

struct LoadTarget {
  std::size_t load_case = 0;  // index into the design's loads
  std::string case_name;
  Member member = Member::TieRod;
  LoadQuantity quantity = LoadQuantity::Force;
  bool magnitude = false;     // "max_abs": the statistic (max) of |force|
  Motion motion = Motion::Heave;  // its case's: the sweep its statistic is taken over

  std::string metricName() const;     // "tie_rod_force", "spring_force", "rod_buckling_safety_factor"
  std::string statisticName(Statistic s) const;  // "max_abs" for the magnitude's max, else the statistic's
  bool operator==(const LoadTarget& o) const {
    return load_case == o.load_case && member == o.member && quantity == o.quantity && magnitude == o.magnitude && motion == o.motion;
  }
};

// One statistic of one metric over one motion (or, with `loads`, of a member's load over heave).
struct StatisticRef {
  Motion motion = Motion::Heave;
  Metric metric = Metric::Camber;
  Statistic statistic = Statistic::Static;
  std::optional<LoadTarget> loads = std::nullopt;
  std::string label() const;  // "camber.gain"; other motions lead with theirs: "roll.camber_ground_left.gain"
  std::string unit(Units units) const;  // "deg/in"
  // The unit of its derivative with respect to a hard-point coordinate: "deg/in per in".
  std::string derivativeUnit(Units units) const;
};

enum class Distribution { Uniform, Normal };

// A target met at a quantile of the manufacturing spread: every hard-point coordinate perturbed
// independently, uniform on +-tolerance or normal with 3 sigma = tolerance (as `slasim tolerance`).
struct RobustSpec {
  double tolerance = 0.0;  // design length unit
  Distribution distribution = Distribution::Uniform;
  double quantile = 0.95;  // a max target's q-quantile <= max, a min target's (1-q)-quantile >= min
};

// value +- tolerance (equality), or min and/or max (inequality), on motion.metric.statistic.
struct Target {
  Motion motion = Motion::Heave;
  Metric metric = Metric::Camber;
  Statistic statistic = Statistic::Static;
  std::optional<Window> window;  // of the motion variable; default: the whole sweep
  std::optional<double> value;
  double tolerance = 0.0;
  std::optional<double> min;
  std::optional<double> max;
  double weight = 1.0;
  std::optional<RobustSpec> robust;
  std::optional<LoadTarget> loads;  // a target on a member's load (over its case's motion: sweptMotion)

  StatisticRef ref() const { return {motion, metric, statistic, loads}; }
  bool isEquality() const { return value.has_value(); }
  std::string label() const;          // "camber.gain", "toe.max_abs_change [-1, 1]"
  std::string desired() const;        // "-1.5 ± 0.02", "≤ 0.05", "in [1, 2]"
  bool met(double achieved) const;
  // How far outside its band `achieved` lies (0 when met), in the statistic's unit.
  double shortfall(double achieved) const;
};

// The motion whose sweep a target's statistic is taken over: its own, or its load case's.
inline Motion sweptMotion(const Target& t) { return t.loads ? t.loads->motion : t.motion; }

// Packaging: what a buildable design must satisfy besides its targets.
enum class ConstraintType {
  InsideWheel,  // knuckle points within rim_radius - clearance of the spin axis
  MinDistance,  // two points at least `value` apart at ride height
  MaxDistance,  // ... at most `value` apart
  OnPlane,      // points stay on a chassis plane
  JointAngle,   // a ball joint's articulation over the heave (and steer) sweep at most `value` deg
};

struct Constraint {
  ConstraintType type = ConstraintType::MinDistance;
  std::vector<HardPoint> points;
  double value = 0.0;   // the distance, the clearance (inside_wheel), the largest angle in deg (joint_angle)
  Vec3<double> origin;  // on_plane, slasim frame, design unit
  Vec3<double> normal;  // on_plane, unit

  std::string label() const;  // "inside_wheel upper_outer", "min_distance upper_outer lower_outer"
  // How a margin (positive = inside) of this constraint is worded: "0.12 in".
  bool isAngle() const { return type == ConstraintType::JointAngle; }
};

// The names of the constraint types as in targets files.
std::string_view name(ConstraintType t);

// Everything an optimisation needs: the starting design, what may move, what to hit.
struct Problem {
  Design design;
  std::vector<Variable> variables;
  std::vector<Target> targets;
  std::vector<Constraint> constraints;

  std::vector<double> start() const;                            // the design's values of the variables
  HardPoints<double> hardpointsAt(const std::vector<double>& x) const;  // the design moved to x
  Design designAt(const std::vector<double>& x) const;
};

// Moves `hardpoints` to x. With the contact patch giving the wheel, keeps it directly below
// the wheel centre when the wheel centre moves fore and aft.
template <typename T>
HardPoints<T> applyVariables(const HardPoints<T>& base, const std::vector<Variable>& variables, const T* x) {
  HardPoints<T> h = base;
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const Variable& v = variables[i];
    // Each coordinate gets the variable's value plus what another variable has already moved it
    // by: that is exactly zero for a coordinate of one variable only, which takes x as it is.
    T& lead = h.coordinate(v.point, v.axis);
    lead = x[i] + (lead - base[v.point][v.axis]);
    for (const Follower& f : v.followers) {
      T& c = h.coordinate(f.point, v.axis);
      c = x[i] + constant<T>(f.offset) + (c - base[f.point][v.axis]);
    }
  }
  // The contact patch stays directly below the wheel centre.
  for (const Variable& v : variables) {
    bool moves_wheel = v.point == HardPoint::WheelCenter;
    for (const Follower& f : v.followers) moves_wheel = moves_wheel || f.point == HardPoint::WheelCenter;
    if (moves_wheel && v.axis == 2) h.coordinate(HardPoint::ContactPatch, 2) = h.coordinate(HardPoint::WheelCenter, 2);
  }
  return h;
}

}  // namespace slasim

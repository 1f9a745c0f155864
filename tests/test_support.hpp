// Shared fixtures and matchers of the tests: the shipped examples, analysed; hand-built
// corners whose kinematics are known in closed form.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "slasim/io/design_reader.hpp"
#include "slasim/analysis.hpp"
#include "slasim/targets.hpp"

namespace slasim::test {

// Names a test parametrized by an example's name after it ("Examples/Invariants.X/fsae_baseline"),
// not by its index, so that a failure says which design failed.
struct ExampleName {
  template <typename Param>
  std::string operator()(const ::testing::TestParamInfo<Param>& info) const {
    return std::string(info.param);
  }
};

inline std::string sourcePath(const std::string& relative) { return std::string(SLASIM_SOURCE_DIR) + "/" + relative; }

inline std::string examplePath(const std::string& name) { return sourcePath("examples/" + name + ".json"); }

inline Design example(const std::string& name) { return io::readDesign(examplePath(name)); }

inline Analysis analyzeDesign(const Design& d) { return analyze(d); }

// The heave position at `travel` (the sweeps of the examples hit it exactly).
inline const SweepPosition& at(const Analysis& a, double travel) {
  for (const SweepPosition& p : a.heave().sweep.positions)
    if (std::abs(p.at - travel) < 1e-9) return p;
  throw std::runtime_error("no sweep position at that travel");
}

// The position of a sweep at motion value `q`.
inline const SweepPosition& at(const Sweep& s, double q) {
  for (const SweepPosition& p : s.positions)
    if (std::abs(p.at - q) < 1e-9) return p;
  throw std::runtime_error("no sweep position at that value");
}

// Equal, parallel, horizontal arms (15 in long about axes at x = 5) and a tie rod of the same
// length parallel to them: the knuckle translates on a parallelogram without turning. Its
// contact point is at C.x = 7 + 15 cos(alpha), travel h = 15 sin(alpha) for arm angle alpha.
inline Design parallelogram() {
  using P = HardPoint;
  Design d;
  d.name = "parallelogram";
  auto& h = d.hardpoints;
  h[P::UpperFrontInner] = {5, 12, 6};
  h[P::UpperRearInner] = {5, 12, -6};
  h[P::UpperOuter] = {20, 12, 0};
  h[P::LowerFrontInner] = {5, 4, 6};
  h[P::LowerRearInner] = {5, 4, -6};
  h[P::LowerOuter] = {20, 4, 0};
  h[P::WheelCenter] = {22, 8, 0};
  h[P::ContactPatch] = {22, 0, 0};
  h[P::TieRodInner] = {5, 8, 3};
  h[P::TieRodOuter] = {20, 8, 3};
  d.vehicle.axle = Axle::Front;
  d.vehicle.wheelbase = 60.0;
  d.vehicle.cg_height = 12.0;
  d.analysis.travel = 6.0;
  d.analysis.steps = 30;
  return d;
}

// A planar linkage without bump steer: unequal arms whose pivot axes run fore and aft, and a
// tie rod that is a copy of the lower arm shifted 3 in forward (its inner joint on the lower
// pivot axis), so the knuckle only moves in the front view and never steers.
inline Design planarUnequalArms() {
  using P = HardPoint;
  Design d = parallelogram();
  d.name = "planar unequal arms";
  auto& h = d.hardpoints;
  h[P::UpperFrontInner] = {8, 12, 6};
  h[P::UpperRearInner] = {8, 12, -6};
  h[P::UpperOuter] = {19, 12.5, 0};
  h[P::TieRodInner] = {5, 4, 3};
  h[P::TieRodOuter] = {20, 4, 3};
  return d;
}

// A steered corner in closed form: a vertical kingpin at x = 20 with zero camber, caster and
// scrub (the wheel centre and the contact point on the kingpin's line), equal and parallel
// arms, a steering arm of length `arm` at the height of the tie rod pointing along `direction`
// in the ground plane (x, z), and a tie rod of length `tie_rod` along x. Steering about the
// vertical axis never moves the wheel up or down.
inline Design steeringCorner(double arm, double direction_x, double direction_z, double tie_rod) {
  using P = HardPoint;
  Design d = parallelogram();
  d.name = "steering corner";
  auto& h = d.hardpoints;
  h[P::WheelCenter] = {20, 8, 0};
  h[P::ContactPatch] = {20, 0, 0};
  const double len = std::hypot(direction_x, direction_z);
  const Vec3<double> outer{20 + arm * direction_x / len, 8, arm * direction_z / len};
  h[P::TieRodOuter] = outer;
  h[P::TieRodInner] = {outer.x - tie_rod, 8, outer.z};
  d.steering = SteeringSettings{2.0, 20, 3.5};
  return d;
}

// Designs with a spring linkage of each kind the loads meet (the loads' tests): the
// parallelogram with a vertical coil-over straight from its lower arm, two thirds of the way out,
// to the chassis above; the baseline with a pullrod from its upper arm down to a rocker low on
// the chassis; the baseline with a coil-over from its upright to the chassis; and the baseline
// with a pushrod on its upright.
inline Design parallelogramWithSpring() {
  using P = HardPoint;
  Design d = parallelogram();
  d.name = "parallelogram with a spring";
  d.layout.actuation.kind = ActuationKind::Direct;
  d.layout.actuation.body = Body::LowerArm;
  d.layout.actuation.rate = 100.0;
  d.hardpoints[P::SpringOuter] = {15, 4, 0};
  d.hardpoints[P::SpringChassis] = {15, 14, 0};
  d.points.add(P::SpringOuter);
  d.points.add(P::SpringChassis);
  d.analysis.travel = 4.0;
  d.analysis.steps = 20;
  return d;
}

inline Design withRockerPoints(Design d, Body body) {
  using P = HardPoint;
  d.layout.actuation.kind = ActuationKind::Rocker;
  d.layout.actuation.body = body;
  for (P p : {P::RodOuter, P::RodInner, P::RockerAxisA, P::RockerAxisB, P::SpringRocker, P::SpringChassis}) d.points.add(p);
  return d;
}

inline Design pullrodCorner() {
  using P = HardPoint;
  Design d = withRockerPoints(example("fsae_baseline"), Body::UpperArm);
  d.name = "baseline with a pullrod";
  auto& h = d.hardpoints;
  h[P::RodOuter] = {22.0, 14.5, -0.8};
  h[P::RodInner] = {9.5, 2.5, -0.8};
  h[P::RockerAxisA] = {8.5, 4.0, -1.8};
  h[P::RockerAxisB] = {8.5, 4.0, 0.2};
  h[P::SpringRocker] = {7.5, 1.0, -0.8};
  h[P::SpringChassis] = {14.0, 1.0, -0.8};
  d.layout.actuation.rate = 150.0;
  return d;
}

inline Design uprightSpringCorner() {
  using P = HardPoint;
  Design d = example("fsae_baseline");
  d.name = "baseline with a coil-over on the upright";
  d.layout.actuation.kind = ActuationKind::Direct;
  d.layout.actuation.body = Body::Upright;
  d.hardpoints[P::SpringOuter] = {22.5, 8.0, 1.0};
  d.hardpoints[P::SpringChassis] = {12.0, 16.0, 1.0};
  d.points.add(P::SpringOuter);
  d.points.add(P::SpringChassis);
  d.layout.actuation.rate = 120.0;
  return d;
}

inline Design uprightPushrodCorner() {
  using P = HardPoint;
  Design d = withRockerPoints(example("fsae_pushrod"), Body::Upright);
  d.name = "baseline with a pushrod on the upright";
  d.hardpoints[P::RodOuter] = {23.0, 6.0, -1.0};
  d.hardpoints[P::RodInner] = {9.63, 16.65, 0.00};
  return d;
}

// A target on motion.metric.statistic: value +- tolerance, or within [min, max].
inline Target valueTarget(Metric m, Statistic s, double value, double tolerance, Motion motion = Motion::Heave) {
  Target t;
  t.motion = motion;
  t.metric = m;
  t.statistic = s;
  t.value = value;
  t.tolerance = tolerance;
  return t;
}
inline Target boundTarget(Metric m, Statistic s, std::optional<double> min, std::optional<double> max, double tolerance = 0.0) {
  Target t;
  t.metric = m;
  t.statistic = s;
  t.min = min;
  t.max = max;
  t.tolerance = tolerance;
  return t;
}

// Vec3 equality to a tolerance, with a readable failure.
inline ::testing::AssertionResult near(const Vec3<double>& a, const Vec3<double>& b, double tolerance) {
  const double d = norm(a - b);
  if (d <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "(" << a.x << ", " << a.y << ", " << a.z << ") and (" << b.x << ", " << b.y << ", " << b.z
                                       << ") are " << d << " apart (tolerance " << tolerance << ")";
}

}  // namespace slasim::test

// EXPECT_CONTAINS(text, part): the text holds the part, else both are printed.
#define EXPECT_CONTAINS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

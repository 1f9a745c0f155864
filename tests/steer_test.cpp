// The steer sweep: a closed-form steering case, Ackermann of ideal and parallel geometry, the
// right wheel as the mirrored left corner, the rack held in heave, bad steering input.
#include <cmath>

#include <gtest/gtest.h>

#include "slasim/analysis.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using P = HardPoint;

// The steer angle theta (deg, ISO yaw: positive turns the front to the left) at rack r of the
// closed-form corner whose steering arm of length a points along the unit ground-plane
// direction (ux, uz), with a lateral tie rod of length L: the root near zero of
// |T(theta) - (T(0) - (L - r, 0))| = L, T(theta) the arm end turned by theta about the vertical
// kingpin. For a forward arm (0, 1) this is (L + a sin(theta) - r)^2 + a^2 (1 - cos(theta))^2 = L^2.
double closedFormSteer(double a, double tie_rod, double r, double ux = 0.0, double uz = 1.0) {
  auto f = [&](double t) {
    // Turning by t: (x, z) -> (x cos t + z sin t, -x sin t + z cos t) (x left, z forward).
    const double x = a * (ux * std::cos(t) + uz * std::sin(t)), z = a * (-ux * std::sin(t) + uz * std::cos(t));
    const double dx = x - (a * ux - tie_rod + r), dz = z - a * uz;
    return dx * dx + dz * dz - tie_rod * tie_rod;
  };
  double lo = -1.2, hi = 1.2;  // f changes sign once on this bracket for these corners
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) < 0) == (f(mid) < 0) ? lo = mid : hi = mid;
  }
  return 0.5 * (lo + hi) * 180.0 / M_PI;
}

// Ackermann (%) from the two wheels' steer angles (deg), track t and wheelbase L.
double ackermannOf(double left, double right, double t, double wheelbase) {
  const double sign = left + right > 0 ? 1.0 : -1.0;
  const double inner = sign * (sign > 0 ? left : right) * M_PI / 180, outer = sign * (sign > 0 ? right : left) * M_PI / 180;
  const double ideal = std::atan(1.0 / (1.0 / std::tan(inner) + t / wheelbase));
  return 100.0 * (inner - outer) / (inner - ideal);
}

TEST(Steer, ClosedFormCornerSteersAsTheLinkageEquationSays) {
  const double a = 3.0, tie_rod = 14.0;
  const Design d = test::steeringCorner(a, 0.0, 1.0, tie_rod);  // arm points forward (+z)
  ASSERT_FALSE(checkGeometry(d.hardpoints, d.layout));
  const Analysis an = analyze(d);
  ASSERT_TRUE(an.result(Motion::Steer) && an.result(Motion::Steer)->complete());
  const Sweep& s = an.result(Motion::Steer)->sweep;
  ASSERT_EQ(s.positions.size(), 41u);
  for (const SweepPosition& p : s.positions) {
    SCOPED_TRACE(p.at);
    // The left wheel at rack r, the right wheel (the left corner at rack -r) mirrored.
    EXPECT_NEAR(p.metrics[Metric::SteerLeft], closedFormSteer(a, tie_rod, p.at), 1e-9);
    EXPECT_NEAR(p.metrics[Metric::SteerRight], -closedFormSteer(a, tie_rod, -p.at), 1e-9);
    // Both contact points stay on the ride-height ground, and nothing but toe moves.
    EXPECT_NEAR(p.state.left.travel, 0.0, 1e-11);
    EXPECT_NEAR(p.state.right.travel, 0.0, 1e-11);
    EXPECT_NEAR(p.metrics[Metric::Camber], 0.0, 1e-9);
    EXPECT_NEAR(p.metrics[Metric::Caster], 0.0, 1e-9);
    // Positive rack (toward the left) turns this forward-arm corner to the left.
    if (p.at > 0) { EXPECT_GT(p.metrics[Metric::MeanSteer], 0.0); }
  }
  // Mean steer per rack at the centre: 1 / a rad per length; ratio = (360 / c) / that.
  const double mean_rate = 180.0 / M_PI / a;
  EXPECT_NEAR(*an.result(Motion::Steer)->statistic(Metric::MeanSteer, Statistic::Gain), mean_rate, 1e-9);
  EXPECT_NEAR(*an.result(Motion::Steer)->statistic(Metric::SteeringRatio, Statistic::Static), 360.0 / 3.5 / mean_rate, 1e-9);
  EXPECT_NEAR(s.positions.back().metrics[Metric::SteeringWheelAngle], 360.0 * 1.0 / 3.5, 1e-9);
  EXPECT_FALSE(s.ride().metrics.has(Metric::Ackermann));  // no steer, no Ackermann
}

TEST(Steer, AckermannOfAngledArmsMatchesTheClosedForm) {
  // Arms behind the axle aimed at the rear-axle centre (the textbook trapezoid rule), at the point
  // half-way to it, and straight back. With a rack and tie rods parallel to it (each wheel on its
  // own tie rod, not the trapezoid's one-piece rod) the textbook aim gives about half of ideal
  // Ackermann: every value here is checked against the closed form above.
  const double wheelbase = 60.0, track = 40.0, a = 3.0, tie_rod = 14.0;
  struct Aim { double x, z; };
  for (const Aim aim : {Aim{-20.0, -60.0}, Aim{-20.0, -30.0}, Aim{0.0, -1.0}}) {
    Design d = test::steeringCorner(a, aim.x, aim.z, tie_rod);
    d.vehicle.wheelbase = wheelbase;
    d.steering = SteeringSettings{1.0, 10, std::nullopt};
    const Analysis an = analyze(d);
    ASSERT_TRUE(an.result(Motion::Steer)->complete());
    const double len = std::hypot(aim.x, aim.z);
    for (const SweepPosition& p : an.result(Motion::Steer)->sweep.positions) {
      if (p.at == 0.0) continue;
      const double left = closedFormSteer(a, tie_rod, p.at, aim.x / len, aim.z / len);
      const double right = -closedFormSteer(a, tie_rod, -p.at, aim.x / len, aim.z / len);
      EXPECT_NEAR(p.metrics[Metric::SteerLeft], left, 1e-9);
      EXPECT_NEAR(p.metrics[Metric::SteerRight], right, 1e-9);
      EXPECT_NEAR(p.metrics[Metric::Ackermann], ackermannOf(left, right, track, wheelbase), 1e-6);
    }
  }
}

TEST(Steer, IdealAndParallelGeometryReadHundredAndZeroPercent) {
  // For small steer a rack with tie rods parallel to it has ideal Ackermann when the arms' lines
  // meet half-way to the rear axle (tan = track / wheelbase) and the tie rods are long (their own
  // angle adds a little); parallel arms give parallel steer.
  const double wheelbase = 60.0;
  Design ideal = test::steeringCorner(3.0, -20.0, -30.0, 400.0);
  Design parallel = test::steeringCorner(3.0, 0.0, -1.0, 14.0);
  for (Design* d : {&ideal, &parallel}) {
    d->vehicle.wheelbase = wheelbase;
    d->steering = SteeringSettings{0.1, 2, std::nullopt};  // small steer: +-0.05 in of rack
  }
  const Analysis a = analyze(ideal), b = analyze(parallel);
  ASSERT_TRUE(a.result(Motion::Steer)->complete() && b.result(Motion::Steer)->complete());
  const Metrics<double>& end_ideal = a.result(Motion::Steer)->sweep.positions.back().metrics;
  EXPECT_NEAR(end_ideal[Metric::Ackermann], 100.0, 1.0);
  EXPECT_NEAR(end_ideal[Metric::AckermannError], 0.0, 1e-4);
  EXPECT_NEAR(b.result(Motion::Steer)->sweep.positions.back().metrics[Metric::Ackermann], 0.0, 0.1);
  // Both ends give the same Ackermann (the right wheel is the mirror).
  EXPECT_NEAR(a.result(Motion::Steer)->sweep.positions.front().metrics[Metric::Ackermann], end_ideal[Metric::Ackermann], 1e-9);
}

TEST(Steer, TheRightWheelIsTheMirroredLeftCornerAtTheOppositeRack) {
  // Solve a right-hand corner model of its own (every point mirrored, x < 0): at rack r, whose
  // +x moves its tie rod inner joint inboard, it must be the mirror of the left corner at -r.
  const Design d = test::example("fsae_baseline");
  HardPoints<double> mirror;
  for (int i = 0; i < kHardPointCount; ++i) mirror.points[i] = mirrored(d.hardpoints.points[i]);
  const Corner<double> left = makeCorner(d.hardpoints), right = makeCorner(mirror);
  for (double r : {-0.8, -0.3, 0.25, 0.9}) {
    for (double angle : {-0.05, 0.0, 0.07}) {
      Pose<double> l, m;
      ASSERT_EQ(poseAt(left, Inputs<double>{angle, -r}, l), Assembly::Ok);
      // The mirrored model's lower circle is oriented by the same rule (angle > 0 lifts).
      ASSERT_EQ(poseAt(right, Inputs<double>{angle, r}, m), Assembly::Ok);
      EXPECT_TRUE(test::near(wishboneState(m).upper_outer, mirrored(wishboneState(l).upper_outer), 1e-12));
      EXPECT_TRUE(test::near(wishboneState(m).tie_rod_outer, mirrored(wishboneState(l).tie_rod_outer), 1e-12));
      EXPECT_TRUE(test::near(m.wheel_center, mirrored(l.wheel_center), 1e-12));
      // The spin axis of a contact-patch wheel points +x on either side (the core's corner is
      // the left one; a right corner is mirrored into it on reading): compare it as a line.
      EXPECT_TRUE(test::near(m.spin_axis, -mirrored(l.spin_axis), 1e-12));
    }
  }
}

TEST(Steer, RackHeldInHeave) {
  Design d = test::example("fsae_baseline");
  const Analysis none = analyze(d), zero = analyze(d, AnalyzeOptions{0.0});
  ASSERT_EQ(none.heave().sweep.positions.size(), zero.heave().sweep.positions.size());
  for (std::size_t k = 0; k < none.heave().sweep.positions.size(); ++k)
    for (int i = 0; i < kMetricCount; ++i)
      EXPECT_EQ(none.heave().sweep.positions[k].metrics.values[i], zero.heave().sweep.positions[k].metrics.values[i]);
  // With the rack displaced, the ride position is at zero travel with the wheel steered, and
  // its toe is the steer sweep's toe at that rack.
  const Analysis moved = analyze(d, AnalyzeOptions{0.5});
  ASSERT_TRUE(moved.heave().complete());
  const SweepPosition& ride = moved.heave().sweep.ride();
  EXPECT_NEAR(ride.pose().travel, 0.0, 1e-11);
  EXPECT_NEAR(wishboneState(ride.pose()).tie_rod_inner.x, d.hardpoints[P::TieRodInner].x + 0.5, 1e-12);
  EXPECT_NEAR(ride.metrics[Metric::Toe], test::at(none.result(Motion::Steer)->sweep, 0.5).metrics[Metric::Toe], 1e-9);
  for (const SweepPosition& p : moved.heave().sweep.positions) EXPECT_NEAR(p.pose().travel, p.at, 1e-11);
  // Bump steer at lock differs from bump steer at the centre.
  EXPECT_GT(std::abs(*moved.statistic(Metric::Toe, Statistic::Gain) - *none.statistic(Metric::Toe, Statistic::Gain)), 1e-3);
}

TEST(Steer, ARackTheLinkageCannotReachEndsTheSweepThere) {
  Design d = test::example("fsae_baseline");
  d.steering->rack_travel = 40.0;  // +-20 in: far beyond the steering arm
  const Analysis a = analyze(d);
  ASSERT_TRUE(a.result(Motion::Steer));
  EXPECT_FALSE(a.result(Motion::Steer)->complete());
  ASSERT_TRUE(a.result(Motion::Steer)->sweep.high_limit && a.result(Motion::Steer)->sweep.low_limit);
  EXPECT_EQ(a.result(Motion::Steer)->sweep.high_limit->reach, Reach::TieRodCannotReach);
  // The binding rack lies beyond every position kept, and just inside it the corner solves.
  const double bind = a.result(Motion::Steer)->sweep.high_limit->reached;
  EXPECT_GT(bind, 1.0);
  EXPECT_LT(bind, 20.0);
  EXPECT_LE(a.result(Motion::Steer)->sweep.positions.back().at, bind + 1e-12);
}

}  // namespace
}  // namespace slasim

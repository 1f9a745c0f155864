// The equilibrium of the members (loads.hpp, loads_analysis.hpp) against independent checks:
// statics by hand, every body's residuals, virtual work, superposition, signs, Euler by hand.
#include <cmath>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "slasim/jet.hpp"
#include "slasim/loads_analysis.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using P = HardPoint;

struct Solved {
  Design design;
  Corner<double> corner;
  Sweep heave;
};

Solved solved(const Design& d) {
  Solved s{d, makeCorner(d.hardpoints, d.layout), {}};
  s.heave = runHeaveSweep(s.corner, motionParams(d), d.analysis.travel, d.analysis.steps);
  return s;
}

MemberLoads<double> loadsAt(const Solved& s, const SweepPosition& p, const AppliedLoad<double>& load) {
  MemberLoads<double> out;
  EXPECT_EQ(solveMemberLoads(s.corner, p.pose(), load, out), Equilibrium::Ok);
  return out;
}

AppliedLoad<double> atContact(const Pose<double>& pose, Vec3<double> force, Vec3<double> moment = {0, 0, 0}) {
  return appliedLoad(pose, force, moment, false);
}

// A member's force on its first end (memberEnds), from the reported axial force.
Vec3<double> onFirstEnd(const Solved& s, const Pose<double>& pose, const MemberLoads<double>& l, Member m) {
  const auto [first, second] = memberEnds(s.corner, pose, m);
  return normalized(second - first) * l[m];
}

struct Wrench {
  Vec3<double> force{0, 0, 0}, moment{0, 0, 0};  // moment about the origin
  void add(const Vec3<double>& f, const Vec3<double>& at) {
    force += f;
    moment += cross(at, f);
  }
};

// The angle (rad) the anti-roll bar's arm has turned at `pose` from its design position, right-handed
// about bar_axis[0] -> [1], from the points alone.
double barArmAngle(const Solved& s, const Pose<double>& pose) {
  const Vec3<double> a = s.design.hardpoints[P::BarAxisA], u = normalized(s.design.hardpoints[P::BarAxisB] - a);
  const auto radial = [&](const Vec3<double>& p) { return (p - a) - u * dot(p - a, u); };
  const Vec3<double> r0 = radial(s.design.hardpoints[P::BarArmEnd]), r = radial(pose.actuation.bar_arm_end);
  return std::atan2(dot(u, cross(r0, r)), dot(r0, r));
}

// The bar's moment on the corner's arm at `self`, the other wheel at `other` (poses of the left-hand
// model): a torsion spring resisting the arms' turn apart, -rate x twist in degrees.
double barMomentOf(const Solved& s, const Pose<double>& self, const Pose<double>& other) {
  return -*s.design.layout.actuation.bar_rate * (barArmAngle(s, self) - barArmAngle(s, other)) * 180.0 / kPi;
}

// Each body's force and moment residuals, worked out from what the solve reports, as fractions
// of the load: |force residual| / |F| and |moment residual| / (|F| r + |M|). `bar_moment`: the
// twisted bar's moment on the bar arm (steer, roll); without it the drop link carries nothing.
void expectEquilibrium(const Solved& s, const Pose<double>& pose, const AppliedLoad<double>& load, const MemberLoads<double>& l,
                       std::optional<double> bar_moment = std::nullopt) {
  const ActuationLayout& al = s.design.layout.actuation;
  const double f_scale = norm(load.force) + norm(load.moment) / s.corner.tyre_radius;
  const double m_scale = f_scale * s.corner.tyre_radius;
  const auto expectBalanced = [&](const Wrench& w, const char* body) {
    EXPECT_LE(norm(w.force), 1e-9 * f_scale) << body;
    EXPECT_LE(norm(w.moment), 1e-9 * m_scale) << body;
  };
  const auto at = [&](P p) { return pointAt(s.corner, pose, p); };
  const double tol = 1e-9 * f_scale;

  if (s.design.layout.suspension == Suspension::MacPherson) {
    // A strut's knuckle: the load, the lower ball joint, the tie rod and the top mount; the top
    // mount's force is the strut's axial force (its spring's) and a part across the strut.
    ASSERT_TRUE(l.strut);
    Wrench knuckle;
    knuckle.add(load.force, load.point);
    knuckle.moment += load.moment;
    knuckle.add(l.lower_outer, at(P::LowerOuter));
    knuckle.add(l.tie_rod_outer, at(P::TieRodOuter));
    knuckle.add(l.strut_top, at(P::StrutTop));
    expectBalanced(knuckle, "knuckle");
    EXPECT_TRUE(test::near(l.lower_outer, onFirstEnd(s, pose, l, Member::LowerFront) + onFirstEnd(s, pose, l, Member::LowerRear), tol));
    EXPECT_TRUE(test::near(l.tie_rod_outer, onFirstEnd(s, pose, l, Member::TieRod), tol));
    const Vec3<double> u = normalized(at(P::StrutTop) - at(P::StrutLower));
    EXPECT_TRUE(test::near(l.strut_top, u * l[Member::Spring] + l.strut_top_transverse, tol));
    EXPECT_NEAR(dot(l.strut_top_transverse, u), 0.0, tol);
    EXPECT_FALSE(l.has(Member::UpperFront) || l.has(Member::UpperRear) || l.has(Member::Rod));
    EXPECT_EQ(l.spring_force, -l[Member::Spring]);
    return;
  }

  // The knuckle: the load, the three joints, and a rod or spring on the upright.
  Wrench knuckle;
  knuckle.add(load.force, load.point);
  knuckle.moment += load.moment;
  knuckle.add(l.upper_outer, at(P::UpperOuter));
  knuckle.add(l.lower_outer, at(P::LowerOuter));
  knuckle.add(l.tie_rod_outer, at(P::TieRodOuter));
  if (al.body == Body::Upright) {
    ASSERT_TRUE(l.upright_joint);
    knuckle.add(l.outer, pose.actuation.outer);
  }
  expectBalanced(knuckle, "knuckle");

  // A joint of plain legs carries what its legs do; the tie rod likewise.
  if (al.body != Body::UpperArm) {
    EXPECT_TRUE(test::near(l.upper_outer, onFirstEnd(s, pose, l, Member::UpperFront) + onFirstEnd(s, pose, l, Member::UpperRear), tol));
  }
  if (al.body != Body::LowerArm) {
    EXPECT_TRUE(test::near(l.lower_outer, onFirstEnd(s, pose, l, Member::LowerFront) + onFirstEnd(s, pose, l, Member::LowerRear), tol));
  }
  EXPECT_TRUE(test::near(l.tie_rod_outer, onFirstEnd(s, pose, l, Member::TieRod), tol));

  const Member carried = al.kind == ActuationKind::Rocker ? Member::Rod : Member::Spring;
  if (al.body != Body::Upright) {
    // The arm carrying the rod: the knuckle's pull, the rod's, its two pivots.
    ASSERT_TRUE(l.rigid_arm);
    const bool upper = al.body == Body::UpperArm;
    const Vec3<double> pf = s.design.hardpoints[upper ? P::UpperFrontInner : P::LowerFrontInner];
    const Vec3<double> pr = s.design.hardpoints[upper ? P::UpperRearInner : P::LowerRearInner];
    Wrench arm;
    arm.add(-(upper ? l.upper_outer : l.lower_outer), at(upper ? P::UpperOuter : P::LowerOuter));
    arm.add(onFirstEnd(s, pose, l, carried), pose.actuation.outer);
    arm.add(l.pivot_front, pf);
    arm.add(l.pivot_rear, pr);
    expectBalanced(arm, "arm");
    const Vec3<double> axis = normalized(pr - pf);
    EXPECT_NEAR(dot(l.pivot_front, axis), dot(l.pivot_rear, axis), tol) << "the axial part shared equally";
  } else {
    EXPECT_TRUE(test::near(l.outer, onFirstEnd(s, pose, l, carried), tol));
  }
  if (al.kind == ActuationKind::Rocker) {
    // The rocker: the rod, the spring, its bearings; no moment about its axis.
    ASSERT_TRUE(l.rocker);
    const Vec3<double> rod_on_rocker = -onFirstEnd(s, pose, l, Member::Rod);  // the rod's other end
    Wrench rocker;
    rocker.add(rod_on_rocker, pose.actuation.rod_inner);
    rocker.add(onFirstEnd(s, pose, l, Member::Spring), pose.actuation.spring_end);
    const Vec3<double> a = s.design.hardpoints[P::RockerAxisA];
    const Vec3<double> axis = normalized(s.design.hardpoints[P::RockerAxisB] - a);
    double about_axis = dot(axis, cross(pose.actuation.rod_inner - a, rod_on_rocker)) +
                        dot(axis, cross(pose.actuation.spring_end - a, onFirstEnd(s, pose, l, Member::Spring)));
    if (al.bar && bar_moment) {
      // The drop link pulls the rocker, and its other end holds the bar arm against the bar's moment.
      const Vec3<double> link_on_rocker = onFirstEnd(s, pose, l, Member::DropLink);
      rocker.add(link_on_rocker, pose.actuation.bar_rocker);
      about_axis += dot(axis, cross(pose.actuation.bar_rocker - a, link_on_rocker));
      const Vec3<double> b = s.design.hardpoints[P::BarAxisA], bar_axis = normalized(s.design.hardpoints[P::BarAxisB] - b);
      const double bar_arm = dot(bar_axis, cross(pose.actuation.bar_arm_end - b, -link_on_rocker)) + *bar_moment;
      EXPECT_LE(std::abs(bar_arm), 1e-9 * m_scale) << "bar arm about the bar's axis";
    } else if (al.bar) {
      EXPECT_TRUE(l.has(Member::DropLink));
      EXPECT_EQ(l[Member::DropLink], 0.0);
    }
    rocker.add(l.rocker_reaction, s.design.hardpoints[P::RockerAxisA]);
    EXPECT_LE(norm(rocker.force), tol) << "rocker";
    EXPECT_LE(std::abs(about_axis), 1e-9 * m_scale) << "rocker about its axis";
  }
  EXPECT_EQ(l.spring_force, -l[Member::Spring]);
}

// ---- statics by hand -------------------------------------------------------------------------

TEST(Loads, ParallelogramUnderAVerticalLoadMatchesStaticsByHand) {
  // Equal parallel arms 15 in long (pivot axes along z at x = 5), the knuckle 8 in tall, the
  // contact point 2 in outboard and 4 in below the lower joint, a vertical spring from the lower
  // arm at 10 in to the chassis at (15, 14). At arm angle a (the knuckle translates), moments
  // about the lower joint: the tie rod (horizontal, 3 in ahead, 4 in up) carries nothing; the
  // upper joint's force is horizontal along the arm with x part W/4, so each upper leg carries
  // -W sqrt(261) / (120 cos a); the lower arm's moment about its axis gives the spring
  // 15 W cos a |d| / (100 (cos a - sin a)), d from the spring's arm end to its chassis end.
  const Solved s = solved(test::parallelogramWithSpring());
  ASSERT_TRUE(s.heave.complete());
  const double w = 100.0;
  for (const SweepPosition& p : s.heave.positions) {
    SCOPED_TRACE(p.at);
    const Pose<double>& pose = p.pose();
    const MemberLoads<double> l = loadsAt(s, p, atContact(pose, {0, w, 0}));
    const double sa = (pointAt(s.corner, pose, P::LowerOuter).y - 4.0) / 15.0, ca = std::sqrt(1 - sa * sa);
    const double leg = -w * std::sqrt(261.0) / (120.0 * ca);
    EXPECT_NEAR(l[Member::UpperFront], leg, 1e-9 * w);
    EXPECT_NEAR(l[Member::UpperRear], leg, 1e-9 * w);
    EXPECT_NEAR(l[Member::TieRod], 0.0, 1e-9 * w);
    EXPECT_FALSE(l.has(Member::LowerFront));  // the arm carrying the spring is one body
    EXPECT_FALSE(l.has(Member::Rod));
    EXPECT_TRUE(test::near(l.upper_outer, {w / 4, w / 4 * sa / ca, 0}, 1e-9 * w));
    EXPECT_TRUE(test::near(l.lower_outer, {-w / 4, -w - w / 4 * sa / ca, 0}, 1e-9 * w));
    const double dx = 10 - 10 * ca, dy = 10 - 10 * sa;
    const double spring = 15 * w * ca * std::hypot(dx, dy) / (100 * (ca - sa));
    EXPECT_NEAR(l.spring_force, spring, 1e-9 * w);
    EXPECT_NEAR(l[Member::Spring], -spring, 1e-9 * w);
    if (p.at == 0.0) {
      EXPECT_NEAR(l.spring_force, 1.5 * w, 1e-9 * w);
      // The arm's load lies in its mid-plane: each pivot takes half, (-W/8, W/4, 0).
      EXPECT_TRUE(test::near(l.pivot_front, {-w / 8, w / 4, 0}, 1e-9 * w));
      EXPECT_TRUE(test::near(l.pivot_rear, {-w / 8, w / 4, 0}, 1e-9 * w));
    }
  }
}

// ---- residuals at every position of every design with a spring --------------------------------

const std::vector<LoadCase>& generalCases() {
  static const std::vector<LoadCase> cases = {
      {"bump", {0, 450, 0}, {0, 0, 0}},
      {"cornering", {-300, 200, 0}, {0, 0, 0}},
      {"braking", {0, 220, -330}, {0, 0, 0}},
      {"combined with aligning torque", {-250, 300, -200}, {40, -1800, 300}},
  };
  return cases;
}

class LoadsOf : public ::testing::TestWithParam<const char*> {
 protected:
  Design design() const {
    const std::string n = GetParam();
    if (n == "parallelogram_with_spring") return test::parallelogramWithSpring();
    if (n == "pullrod") return test::pullrodCorner();
    if (n == "upright_spring") return test::uprightSpringCorner();
    if (n == "upright_pushrod") return test::uprightPushrodCorner();
    return test::example(n);
  }
};

TEST_P(LoadsOf, EveryBodyIsInEquilibriumAtEveryPosition) {
  const Design d = design();
  ASSERT_FALSE(checkGeometry(d.hardpoints, d.layout));
  const Solved s = solved(d);
  ASSERT_TRUE(s.heave.complete());
  std::vector<LoadCase> cases = generalCases();
  cases.insert(cases.end(), d.loads.begin(), d.loads.end());  // the example's own
  for (const LoadCase& c : cases) {
    SCOPED_TRACE(c.name);
    for (bool at_centre : {false, true})
      for (const SweepPosition& p : s.heave.positions) {
        SCOPED_TRACE(p.at);
        const AppliedLoad<double> load = appliedLoad(p.pose(), c.force, c.moment, at_centre);
        expectEquilibrium(s, p.pose(), load, loadsAt(s, p, load));
      }
  }
}

TEST_P(LoadsOf, AVerticalLoadAtTheContactPointIsTheSpringForceTimesTheMotionRatio) {
  // Virtual work with the rack held: W dtravel = F_spring dspring_travel.
  const Solved s = solved(design());
  for (const SweepPosition& p : s.heave.positions) {
    SCOPED_TRACE(p.at);
    const MemberLoads<double> l = loadsAt(s, p, atContact(p.pose(), {0, 450, 0}));
    EXPECT_NEAR(l.spring_force * p.metrics[Metric::MotionRatio], 450.0, 1e-9 * 450.0);
  }
}

TEST_P(LoadsOf, AForeAftForceReactedByTheChassisActsAtTheWheelCentre) {
  // Inboard brakes: the case at the contact point with its fore-aft part at the wheel centre
  // equals, by superposition, the rest of the force at the contact point plus the fore-aft
  // part as a force through the wheel centre.
  const Solved s = solved(design());
  const Vec3<double> f{-120, 260, -330};
  for (const SweepPosition& p : s.heave.positions) {
    SCOPED_TRACE(p.at);
    const Pose<double>& pose = p.pose();
    const MemberLoads<double> inboard = loadsAt(s, p, appliedLoad(pose, f, {0, 0, 0}, true));
    const MemberLoads<double> rest = loadsAt(s, p, atContact(pose, {f.x, f.y, 0}));
    const MemberLoads<double> at_centre = loadsAt(s, p, AppliedLoad<double>{{0, 0, f.z}, pose.wheel_center, {0, 0, 0}});
    const MemberLoads<double> outboard = loadsAt(s, p, atContact(pose, f));
    for (int i = 0; i < kMemberCount; ++i)
      if (inboard.has(static_cast<Member>(i))) {
        EXPECT_NEAR(inboard.force[i], rest.force[i] + at_centre.force[i], 1e-9 * 450) << i;
      }
    EXPECT_TRUE(test::near(inboard.lower_outer, rest.lower_outer + at_centre.lower_outer, 1e-9 * 450));
    EXPECT_NEAR(inboard.spring_force, rest.spring_force + at_centre.spring_force, 1e-9 * 450);
    // ... and differs from the same force reacted at the wheel (outboard brakes).
    EXPECT_GT(norm(inboard.upper_outer - outboard.upper_outer) + norm(inboard.lower_outer - outboard.lower_outer), 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Designs, LoadsOf,
                         ::testing::Values("fsae_pushrod", "parallelogram_with_spring", "pullrod", "upright_spring", "upright_pushrod",
                                           "macpherson_front"),
                         test::ExampleName());

// ---- on the steer and roll sweeps -----------------------------------------------------------------

// The design's corner at a position of a steer or roll sweep and the other wheel (left-hand designs).
struct UnderLoad {
  const Pose<double>* self;
  const Pose<double>* other;
  Vec3<double> contact;
};

UnderLoad underLoad(const Solved& s, Motion motion, const SweepPosition& p) {
  if (motion == Motion::Roll) {
    // The lowest point of the wheel on the rolled ground, normal (sin phi, cos phi, 0).
    const double phi = p.at * kPi / 180.0;
    const Vec3<double> n{std::sin(phi), std::cos(phi), 0.0}, spin = p.state.left.spin_axis;
    const Vec3<double> down = normalized(spin * dot(n, spin) - n);
    return {&p.state.left, &p.state.right, p.state.left.wheel_center + down * s.corner.tyre_radius};
  }
  return {&p.state.left, &p.state.right, p.state.left.contact};
}

TEST_P(LoadsOf, EveryBodyIsInEquilibriumAtEverySteerAndRollPosition) {
  const Design d = design();
  const Solved s = solved(d);
  const Analysis a = analyze(d);
  std::vector<LoadCase> cases = generalCases();
  cases.insert(cases.end(), d.loads.begin(), d.loads.end());
  for (Motion motion : {Motion::Steer, Motion::Roll}) {
    const MotionResult* r = a.result(motion);
    if (!r) continue;  // no steering block
    SCOPED_TRACE(std::string(info(motion).name));
    ASSERT_TRUE(r->complete());
    for (const LoadCase& c : cases) {
      SCOPED_TRACE(c.name);
      for (const SweepPosition& p : r->sweep.positions) {
        SCOPED_TRACE(p.at);
        const UnderLoad u = underLoad(s, motion, p);
        const CornerUnderLoad<double> under = cornerUnderLoad(s.corner, motion, p.state, p.at, false);
        ASSERT_EQ(under.pose, u.self);
        EXPECT_TRUE(test::near(under.contact, u.contact, 1e-12));
        MemberLoads<double> l;
        ASSERT_EQ(solveCornerLoads(s.corner, under, c.force, c.moment, false, l), Equilibrium::Ok);
        std::optional<double> bar;
        if (d.layout.actuation.bar) bar = barMomentOf(s, *u.self, *u.other);
        expectEquilibrium(s, *u.self, AppliedLoad<double>{c.force, u.contact, c.moment}, l, bar);
      }
    }
  }
}

TEST_P(LoadsOf, AtRackCentredAndWithoutRollTheLoadsAreTheHeaveCasesAtRideHeight) {
  const Design d = design();
  const Solved s = solved(d);
  const Analysis a = analyze(d);
  const SweepPosition& ride = s.heave.ride();
  for (Motion motion : {Motion::Steer, Motion::Roll}) {
    const MotionResult* r = a.result(motion);
    if (!r) continue;
    SCOPED_TRACE(std::string(info(motion).name));
    const SweepPosition& zero = r->sweep.ride();
    ASSERT_EQ(zero.at, 0.0);
    for (const LoadCase& c : generalCases()) {
      SCOPED_TRACE(c.name);
      const double scale = 1e-9 * (norm(c.force) + norm(c.moment) / s.corner.tyre_radius);
      const MemberLoads<double> heave = loadsAt(s, ride, atContact(ride.pose(), c.force, c.moment));
      MemberLoads<double> l;
      ASSERT_EQ(solveCornerLoads(s.corner, cornerUnderLoad(s.corner, motion, zero.state, 0.0, false), c.force, c.moment, false, l),
                Equilibrium::Ok);
      ASSERT_EQ(l.present, heave.present);
      for (int i = 0; i < kMemberCount; ++i) {
        if (heave.has(static_cast<Member>(i))) {
          EXPECT_NEAR(l.force[i], heave.force[i], scale) << kMemberNames[i];
        }
      }
      EXPECT_TRUE(test::near(l.lower_outer, heave.lower_outer, scale));
      EXPECT_TRUE(test::near(l.tie_rod_outer, heave.tie_rod_outer, scale));
      EXPECT_NEAR(l.spring_force, heave.spring_force, scale);
    }
  }
}

TEST(Loads, VirtualWorkHoldsAtEverySteerAndRollPositionWithTheBarTwisted) {
  // The design's corner moved alone by its arm angle (rack and the other wheel held): a vertical
  // load W at the contact point, the spring's compression C and the bar's moment M on its arm do
  // no work together, W dy + C dL + M dphi = 0 (dL the spring's lengthening, dphi the bar arm's
  // turn), by central differences of the poses: the whole chain of knuckle, arm, rod, rocker, drop
  // link and bar against energy alone.
  const Design d = test::example("fsae_pushrod");
  ASSERT_TRUE(d.layout.actuation.bar && d.layout.actuation.bar_rate);
  const Solved s = solved(d);
  const Analysis a = analyze(d);
  const double w = 450.0, h = 1e-6;
  double largest_link = 0.0;
  for (Motion motion : {Motion::Steer, Motion::Roll}) {
    SCOPED_TRACE(std::string(info(motion).name));
    for (const SweepPosition& p : a.result(motion)->sweep.positions) {
      SCOPED_TRACE(p.at);
      const UnderLoad u = underLoad(s, motion, p);
      MemberLoads<double> l;
      ASSERT_EQ(solveCornerLoads(s.corner, cornerUnderLoad(s.corner, motion, p.state, p.at, false), Vec3<double>{0, w, 0},
                                 Vec3<double>{0, 0, 0}, false, l),
                Equilibrium::Ok);
      const Vec3<double> contact_local = u.self->frame.toLocal(u.contact);
      const auto moved = [&](double by) {
        Pose<double> q;
        EXPECT_EQ(poseAt(s.corner, Inputs<double>{u.self->inputs.arm_angle + by, u.self->inputs.rack}, q), Assembly::Ok);
        return std::tuple{q.frame.pointFromLocal(contact_local).y, q.spring_length, barArmAngle(s, q)};
      };
      const auto [y1, l1, phi1] = moved(h);
      const auto [y0, l0, phi0] = moved(-h);
      const double m = barMomentOf(s, *u.self, *u.other);
      const double work = w * (y1 - y0) + l.spring_force * (l1 - l0) + m * (phi1 - phi0);
      EXPECT_LE(std::abs(work), 1e-6 * w * std::abs(y1 - y0)) << "W dy " << w * (y1 - y0) << ", M dphi " << m * (phi1 - phi0);
      largest_link = std::max(largest_link, std::abs(l[Member::DropLink]));
    }
  }
  EXPECT_GT(largest_link, 10.0);  // the bar is really twisted: tens of lbf through the drop link in roll
}

TEST(Loads, TheBarHoldsTheJouncedWheelUpInRoll) {
  // Rolled toward the corner (its wheel in jounce, the other in rebound), the twisted bar pushes the
  // wheel down as well as the spring does: under the same vertical load the spring carries less than
  // with no bar, and the rolled-away corner's more; at no roll, the same.
  Design d = test::example("fsae_pushrod");
  const Solved s = solved(d);
  d.layout.actuation.bar_rate = 1e-12;  // the same linkage, the bar all but free
  const Solved free_bar = solved(d);
  const Analysis a = analyze(s.design);
  for (const SweepPosition& p : a.result(Motion::Roll)->sweep.positions) {
    SCOPED_TRACE(p.at);
    MemberLoads<double> with, without;
    ASSERT_EQ(solveCornerLoads(s.corner, cornerUnderLoad(s.corner, Motion::Roll, p.state, p.at, false), Vec3<double>{0, 450, 0},
                               Vec3<double>{0, 0, 0}, false, with),
              Equilibrium::Ok);
    ASSERT_EQ(solveCornerLoads(free_bar.corner, cornerUnderLoad(free_bar.corner, Motion::Roll, p.state, p.at, false),
                               Vec3<double>{0, 450, 0}, Vec3<double>{0, 0, 0}, false, without),
              Equilibrium::Ok);
    const double travel = p.state.left.travel;
    if (travel > 1e-3) {
      EXPECT_LT(with.spring_force, without.spring_force - 1.0);
    } else if (travel < -1e-3) {
      EXPECT_GT(with.spring_force, without.spring_force + 1.0);
    } else if (p.at == 0.0) {
      EXPECT_NEAR(with.spring_force, without.spring_force, 1e-9 * 450);
    }
  }
}

TEST(Loads, TheAnalysisTakesEachCaseOverTheSweepItNames) {
  Design d = test::example("fsae_pushrod");
  const Analysis a = analyze(d);
  std::vector<LoadCase> cases = {generalCases()[1], generalCases()[1], generalCases()[1]};
  cases[1].motion = Motion::Steer;
  cases[2].motion = Motion::Roll;
  LoadSweeps sweeps{};
  for (const MotionResult& m : a.motions) sweeps[static_cast<int>(m.motion())] = &m.sweep;
  const LoadsResult r = analyzeLoads(d, a.corner, sweeps, cases, d.tubes);
  ASSERT_FALSE(r.problem);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Sweep& sweep = a.result(cases[k].motion)->sweep;
    const CaseLoads& c = r.analysis.cases[k];
    ASSERT_EQ(c.positions.size(), sweep.positions.size());
    for (std::size_t i = 0; i < sweep.positions.size(); ++i) {
      EXPECT_EQ(c.positions[i].at, sweep.positions[i].at);
      EXPECT_EQ(c.positions[i].travel, k == 0 ? sweep.positions[i].at : sweep.positions[i].state.left.travel);
    }
  }
  // The cornering case's tie rod changes with the rack, and the drop link pulls one way rolled left
  // and the other rolled right.
  const auto& steer = r.analysis.cases[1].positions;
  EXPECT_GT(std::abs(steer.front().loads[Member::TieRod] - steer.back().loads[Member::TieRod]), 1.0);
  const auto& roll = r.analysis.cases[2].positions;
  EXPECT_LT(roll.front().loads[Member::DropLink] * roll.back().loads[Member::DropLink], -1.0);
  // Without its sweep, a case is a problem, not a guess.
  sweeps[static_cast<int>(Motion::Steer)] = nullptr;
  const LoadsResult missing = analyzeLoads(d, a.corner, sweeps, cases, d.tubes);
  ASSERT_TRUE(missing.problem);
  EXPECT_EQ(missing.problem->load_case, 1u);
  EXPECT_EQ(missing.problem->why, Equilibrium::NoMotion);
}

// ---- signs -------------------------------------------------------------------------------------

TEST(Loads, APushrodIsInCompressionAndAPullrodInTensionInBump) {
  for (const auto& [d, sign] : {std::pair{test::example("fsae_pushrod"), -1.0}, std::pair{test::pullrodCorner(), 1.0}}) {
    SCOPED_TRACE(d.name);
    const Solved s = solved(d);
    for (const SweepPosition& p : s.heave.positions) {
      const MemberLoads<double> l = loadsAt(s, p, atContact(p.pose(), {0, 450, 0}));
      EXPECT_GT(sign * l[Member::Rod], 0.0) << p.at;
      EXPECT_GT(l.spring_force, 0.0) << "the spring is compressed: " << p.at;
    }
  }
}

TEST(Loads, ACorneringForceInboardPutsTheUpperArmInTensionAndTheLowerInCompression) {
  // The ground pushes the tyre inboard (-x) 4 in below the lower joint: about the lower joint the
  // knuckle's top swings outboard, so the upper arm holds it in (tension: each leg pulls the joint
  // toward its pivot) and the lower arm pushes the joint outboard (W/2 + W of the load).
  const Solved s = solved(test::parallelogramWithSpring());
  const SweepPosition& ride = s.heave.ride();
  const MemberLoads<double> l = loadsAt(s, ride, atContact(ride.pose(), {-300, 0, 0}));
  EXPECT_GT(l[Member::UpperFront], 0.0);
  EXPECT_GT(l[Member::UpperRear], 0.0);
  EXPECT_TRUE(test::near(l.upper_outer, {-150, 0, 0}, 1e-9));
  EXPECT_TRUE(test::near(l.lower_outer, {450, 0, 0}, 1e-9));
}

// ---- tubes ----------------------------------------------------------------------------------------

TEST(Loads, EulerBucklingOfAKnownTubeByHand) {
  // 0.625 x 0.035 in steel: id 0.555, A = pi (0.625^2 - 0.555^2) / 4 = 0.0648739 in^2,
  // I = pi (0.625^4 - 0.555^4) / 64 = 0.00283276 in^4; 15 in long under 1000 lbf of compression:
  // pi^2 29e6 I / (15^2 1000) = 3.60350, stress -15414.5 psi, 63 ksi yield / 15414.5 = 4.08705.
  const Tube t{0.625, 0.035, 29.0e6, 63.0e3};
  EXPECT_NEAR(t.area(), 0.06487388829662928, 1e-15);
  EXPECT_NEAR(t.inertia(), 0.0028327588786525026, 1e-15);
  const TubeValues v = tubeValues(t, -1000.0, 15.0);
  ASSERT_TRUE(v.buckling);
  EXPECT_NEAR(*v.buckling, 3.6035025572588317, 1e-12);
  EXPECT_NEAR(v.stress, -15414.522333355468, 1e-9);
  ASSERT_TRUE(v.yield_factor);
  EXPECT_NEAR(*v.yield_factor, 4.0870549626876445, 1e-12);
  const TubeValues pulled = tubeValues(t, 1000.0, 15.0);
  EXPECT_FALSE(pulled.buckling);  // no buckling in tension
  EXPECT_GT(pulled.stress, 0.0);
  EXPECT_FALSE(tubeValues(Tube{0.625, 0.035, 29.0e6, std::nullopt}, -1000.0, 15.0).yield_factor);
}

// ---- over the sweep ------------------------------------------------------------------------------

TEST(Loads, TheAnalysisSolvesEveryCaseAtEveryPositionAndFindsEachMembersWorst) {
  Design d = test::example("fsae_pushrod");
  d.tubes.fallback = Tube{0.625, 0.035, 29.0e6, 63.0e3};
  d.tubes.own[static_cast<int>(Member::Rod)] = Tube{0.5, 0.049, 29.0e6, std::nullopt};
  const Solved s = solved(d);
  const LoadsResult r = analyzeLoads(d, s.corner, s.heave, generalCases(), d.tubes);
  ASSERT_FALSE(r.problem);
  const LoadsAnalysis& a = r.analysis;
  ASSERT_EQ(a.cases.size(), generalCases().size());
  EXPECT_TRUE(a.has(Member::Rod));
  EXPECT_TRUE(a.has(Member::DropLink));
  EXPECT_FALSE(a.has(Member::LowerFront));  // the lower arm carries the pushrod
  double most_compressed = 0.0;
  for (std::size_t k = 0; k < a.cases.size(); ++k) {
    ASSERT_EQ(a.cases[k].positions.size(), s.heave.positions.size());
    for (const LoadPosition& p : a.cases[k].positions) {
      const auto& rod = p.tube[static_cast<int>(Member::Rod)];
      ASSERT_TRUE(rod);
      EXPECT_FALSE(rod->yield_factor);  // its own tube has no yield strength: the default's is not used
      EXPECT_NEAR(p.loads.length[static_cast<int>(Member::Rod)], s.corner.actuation->rod_length, 1e-9);
      EXPECT_FALSE(p.tube[static_cast<int>(Member::Spring)]);  // the spring is no tube
      most_compressed = std::min(most_compressed, p.loads[Member::Rod]);
    }
  }
  ASSERT_TRUE(a.summary[static_cast<int>(Member::Rod)].compression);
  EXPECT_EQ(a.summary[static_cast<int>(Member::Rod)].compression->value, most_compressed);
  EXPECT_TRUE(a.summary[static_cast<int>(Member::Rod)].buckling);
  // Braking with outboard brakes acts at the contact point; inboard, at the wheel centre.
  EXPECT_FALSE(a.cases[2].fore_aft_at_centre);
  d.vehicle.brakes = Reaction::Inboard;
  EXPECT_EQ(foreAftAtCentre(d.vehicle, generalCases()[2]), std::optional<bool>(true));
  d.vehicle.brakes = Reaction::None;
  EXPECT_FALSE(foreAftAtCentre(d.vehicle, generalCases()[2]));
  EXPECT_EQ(foreAftAtCentre(d.vehicle, generalCases()[0]), std::optional<bool>(false));  // no fore-aft part
}

// ---- derivatives ---------------------------------------------------------------------------------

TEST(Loads, TheSolveCarriesExactDerivativesThroughJets) {
  // Every member force differentiated by a Jet with respect to a hard-point coordinate, at a fixed
  // lower-arm angle, against central differences (the ground for targets and sensitivities).
  using J = ceres::Jet<double, 1>;
  for (const Design& d : {test::example("fsae_pushrod"), test::pullrodCorner(), test::uprightPushrodCorner()}) {
    SCOPED_TRACE(d.name);
    for (const auto& [point, axis] : {std::pair{P::UpperOuter, 0}, std::pair{P::RodOuter, 1}, std::pair{P::RockerAxisA, 2}}) {
      SCOPED_TRACE(std::string(name(point)) + "." + "xyz"[axis]);
      const auto forces = [&, point = point, axis = axis](auto scalar, double h) {
        using T = decltype(scalar);
        HardPoints<T> hp = d.hardpoints.cast<T>();
        hp.coordinate(point, axis) += constant<T>(h);
        if constexpr (!std::is_same_v<T, double>) hp.coordinate(point, axis).v[0] = 1.0;
        const Corner<T> c = makeCorner(hp, d.layout);
        Pose<T> pose;
        EXPECT_EQ(poseAt(c, Inputs<T>{constant<T>(0.03), constant<T>(0)}, pose), Assembly::Ok);
        MemberLoads<T> l;
        EXPECT_EQ(solveMemberLoads(c, pose, appliedLoad(pose, Vec3<T>::of(-250, 300, -200), Vec3<T>::of(40, -1800, 300), false), l),
                  Equilibrium::Ok);
        return l;
      };
      const MemberLoads<J> jet = forces(J(0.0), 0.0);
      const double h = 1e-6;
      const MemberLoads<double> up = forces(0.0, h), down = forces(0.0, -h);
      for (int i = 0; i < kMemberCount; ++i) {
        if (!jet.has(static_cast<Member>(i))) continue;
        const double fd = (up.force[i] - down.force[i]) / (2 * h);
        EXPECT_NEAR(jet.force[i].v[0], fd, 1e-5 * (1.0 + std::abs(fd))) << kMemberNames[i];
        EXPECT_NEAR(jet.force[i].a, forces(0.0, 0.0).force[i], 1e-9) << kMemberNames[i];
      }
    }
  }
}

// ---- where there is no equilibrium ------------------------------------------------------------------

TEST(Loads, ACornerWithoutASpringHasNoEquilibrium) {
  const Solved s = solved(test::example("fsae_baseline"));
  MemberLoads<double> l;
  EXPECT_EQ(solveMemberLoads(s.corner, s.heave.ride().pose(), atContact(s.heave.ride().pose(), {0, 450, 0}), l), Equilibrium::NoSpring);
  const LoadsResult r = analyzeLoads(s.design, s.corner, s.heave, generalCases(), {});
  ASSERT_TRUE(r.problem);
  EXPECT_EQ(r.problem->why, Equilibrium::NoSpring);
}

TEST(Loads, TwoMembersInLineAreSingular) {
  // A coil-over from the upright on the tie rod's line: the knuckle's columns are dependent.
  Design d = test::uprightSpringCorner();
  const Vec3<double> tro = d.hardpoints[P::TieRodOuter], along = d.hardpoints[P::TieRodInner] - tro;
  d.hardpoints[P::SpringOuter] = tro - along * 0.05;
  d.hardpoints[P::SpringChassis] = tro + along * 0.7;
  const Corner<double> c = makeCorner(d.hardpoints, d.layout);
  Pose<double> pose;
  ASSERT_EQ(poseAt(c, Inputs<double>{0.0, 0.0}, pose), Assembly::Ok);
  MemberLoads<double> l;
  EXPECT_EQ(solveMemberLoads(c, pose, atContact(pose, {0, 450, 0}), l), Equilibrium::KnuckleSingular);
  // Off the line by a little, it is not.
  d.hardpoints[P::SpringChassis].y += 1.0;
  const Corner<double> off = makeCorner(d.hardpoints, d.layout);
  ASSERT_EQ(poseAt(off, Inputs<double>{0.0, 0.0}, pose), Assembly::Ok);
  EXPECT_EQ(solveMemberLoads(off, pose, atContact(pose, {0, 450, 0}), l), Equilibrium::Ok);
}

TEST(Loads, ALegThroughTheRigidArmsJointIsSingular) {
  // With an arm rigid, moments about its ball joint leave the other arm's legs and the tie rod
  // (axialForcesAbout). A leg whose line passes through that joint has no moment about it. (On a
  // corner that geometry does not assemble: the kinematics is singular where the statics is, so
  // the check is of the system alone, in inches.)
  const Vec3<double> joint{0, 0, 0}, legs{0, 10, 0}, tie{3, 1, 0};
  const Vec3<double> along = normalized(legs - joint), other = normalized(Vec3<double>{0.3, 0.2, 1.0});
  const Vec3<double> a3 = normalized(Vec3<double>{0.1, 0.2, 1.0});
  const AppliedLoad<double> load{{0, 450, 0}, {2, -10, 1}, {0, 0, 0}};
  double t1 = 0, t2 = 0, t3 = 0;
  EXPECT_FALSE(detail::axialForcesAbout(joint, legs, along, other, tie, a3, load, t1, t2, t3));
  // Off the line by a thousandth of a radian, it is not, and its three forces hold the moment.
  const Vec3<double> off = normalized(along + Vec3<double>{0, 0, 1e-3});
  ASSERT_TRUE(detail::axialForcesAbout(joint, legs, off, other, tie, a3, load, t1, t2, t3));
  const Vec3<double> m = cross(legs - joint, off * t1 + other * t2) + cross(tie - joint, a3 * t3) + cross(load.point - joint, load.force);
  EXPECT_LT(norm(m), 1e-9 * norm(load.force) * norm(load.point - joint));
}

TEST(Loads, ARodThroughItsArmsPivotAxisIsSingular) {
  Design d = test::example("fsae_pushrod");
  // The rod's rocker end on the line from its arm end through lower_front_inner: the rod has no
  // moment about the lower arm's pivot axis.
  const Vec3<double> outer = d.hardpoints[P::RodOuter];
  const double length = norm(d.hardpoints[P::RodInner] - outer);
  d.hardpoints[P::RodInner] = outer + normalized(d.hardpoints[P::LowerFrontInner] - outer) * length;
  const Corner<double> c = makeCorner(d.hardpoints, d.layout);
  Pose<double> pose;
  ASSERT_EQ(poseAt(c, Inputs<double>{0.0, 0.0}, pose), Assembly::Ok);
  MemberLoads<double> l;
  EXPECT_EQ(solveMemberLoads(c, pose, atContact(pose, {0, 450, 0}), l), Equilibrium::ArmSingular);
}

TEST(Loads, ASpringThroughTheRockerAxisIsSingular) {
  Design d = test::example("fsae_pushrod");
  // The spring's chassis end on the line from its rocker end through axis[0]: no moment arm.
  d.hardpoints[P::SpringChassis] = d.hardpoints[P::RockerAxisA] + (d.hardpoints[P::RockerAxisA] - d.hardpoints[P::SpringRocker]);
  const Corner<double> c = makeCorner(d.hardpoints, d.layout);
  Pose<double> pose;
  ASSERT_EQ(poseAt(c, Inputs<double>{0.0, 0.0}, pose), Assembly::Ok);
  MemberLoads<double> l;
  EXPECT_EQ(solveMemberLoads(c, pose, atContact(pose, {0, 450, 0}), l), Equilibrium::RockerSingular);
}

}  // namespace
}  // namespace slasim

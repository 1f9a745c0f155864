// The geometric primitives of include/slasim/geometry.hpp against hand-computed cases: the
// rotation circle, circle-sphere intersection (both branches, the tangent case, every way of not
// meeting, and its exact derivative against a central difference), planes through three points,
// homogeneous points and lines (parallel lines meet at infinity), the kFarAway test, mirrors.
#include <cmath>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "slasim/constants.hpp"
#include "slasim/geometry.hpp"
#include "slasim/jet.hpp"
#include "slasim/pose.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using V = Vec3<double>;

// The circle of radius r about the z axis through `centre`, u = x, v = y.
Circle<double> flatCircle(const V& centre, double r) { return {centre, {0, 0, 1}, {1, 0, 0}, {0, 1, 0}, r}; }

TEST(RotationCircle, CentreRadiusAndBasisOfAPointTurningAboutAnAxis) {
  // (4, 5, 2) about the vertical line x = 1, y = 0 (direction +z): centre (1, 0, 2), radius
  // |(3, 5)| = sqrt(34), u toward the point, v = z x u.
  const Circle<double> c = rotationCircle<double>({1, 0, 0}, {1, 0, 4}, {4, 5, 2});
  EXPECT_TRUE(test::near(c.normal, {0, 0, 1}, 1e-15));
  EXPECT_TRUE(test::near(c.centre, {1, 0, 2}, 1e-15));
  EXPECT_NEAR(c.radius, std::sqrt(34.0), 1e-15);
  EXPECT_TRUE(test::near(c.u, V{3, 5, 0} / std::sqrt(34.0), 1e-15));
  EXPECT_TRUE(test::near(c.v, V{-5, 3, 0} / std::sqrt(34.0), 1e-15));
  // Angle 0 is the point itself; a quarter turn (right-handed about the normal) is centre + r v.
  EXPECT_TRUE(test::near(c.at(0.0), {4, 5, 2}, 1e-14));
  EXPECT_TRUE(test::near(c.at(M_PI / 2), {-4, 3, 2}, 1e-14));
  EXPECT_TRUE(test::near(c.at(M_PI), {-2, -5, 2}, 1e-14));
  // The axis given the other way round turns the other way.
  const Circle<double> back = rotationCircle<double>({1, 0, 4}, {1, 0, 0}, {4, 5, 2});
  EXPECT_TRUE(test::near(back.at(M_PI / 2), {6, -3, 2}, 1e-14));
}

TEST(RotationCircle, CosSinOfInvertsAtAndReversedTurnsBack) {
  const Circle<double> c = rotationCircle<double>({0.3, -1, 2}, {1.3, 0.5, 1}, {2, 4, -1});
  for (double angle : {-2.5, -0.4, 0.0, 0.7, 3.0}) {
    const V p = c.at(angle);
    double cs, sn;
    c.cosSinOf(p, cs, sn);
    EXPECT_NEAR(cs, std::cos(angle), 1e-13);
    EXPECT_NEAR(sn, std::sin(angle), 1e-13);
    EXPECT_TRUE(test::near(c.atCosSin(std::cos(angle), std::sin(angle)), p, 1e-14));
    EXPECT_TRUE(test::near(c.reversed().at(-angle), p, 1e-13));
    // On the circle: in its plane, at its radius.
    EXPECT_NEAR(dot(p - c.centre, c.normal), 0.0, 1e-13);
    EXPECT_NEAR(norm(p - c.centre), c.radius, 1e-13);
  }
  // A point off the plane reads as its projection.
  double cs, sn;
  c.cosSinOf(c.at(0.9) + c.normal * 5.0, cs, sn);
  EXPECT_NEAR(std::atan2(sn, cs), 0.9, 1e-13);
}

TEST(CircleSphere, BothBranchesOfACoplanarCase) {
  // Circle x^2 + y^2 = 25 (z = 0); sphere about (6, 0, 12) of radius 13 cuts the plane z = 0 in
  // a circle of radius 5 about (6, 0): the two meet at x = 3, y = +-4.
  const Circle<double> c = flatCircle({0, 0, 0}, 5.0);
  const V centre{6, 0, 12};
  const CircleSphereSetup<double> s = circleSphereSetup(c, centre, 13.0);
  EXPECT_TRUE(test::near(s.foot, {3, 0, 0}, 1e-14));
  EXPECT_TRUE(test::near(s.across, {0, 6, 0}, 1e-14));  // normal x (centre line), length d = 6
  EXPECT_NEAR(s.height_sq, 16.0, 1e-12);                 // 4^2
  EXPECT_NEAR(s.scale_sq, 16.0 / 36.0, 1e-14);
  V plus, minus;
  ASSERT_TRUE(circleSphere(c, centre, 13.0, +1, plus));
  ASSERT_TRUE(circleSphere(c, centre, 13.0, -1, minus));
  EXPECT_TRUE(test::near(plus, {3, 4, 0}, 1e-14));
  EXPECT_TRUE(test::near(minus, {3, -4, 0}, 1e-14));
}

TEST(CircleSphere, ASkewCaseLiesOnBothAndTheBranchIsTheSideOfTheCentreLine) {
  const Circle<double> c = rotationCircle<double>({0.5, -1, 0.2}, {1.5, 0.8, -0.6}, {3, 2, 1});
  const V centre{2.1, 3.4, -0.7};
  const double radius = 2.5;
  const CircleSphereSetup<double> s = circleSphereSetup(c, centre, radius);
  ASSERT_GT(s.height_sq, 0.0);
  V out[2];
  for (int i = 0; i < 2; ++i) {
    const int branch = i == 0 ? 1 : -1;
    ASSERT_TRUE(circleSphere(c, centre, radius, branch, out[i]));
    EXPECT_NEAR(norm(out[i] - c.centre), c.radius, 1e-12);
    EXPECT_NEAR(dot(out[i] - c.centre, c.normal), 0.0, 1e-12);
    EXPECT_NEAR(norm(out[i] - centre), radius, 1e-12);
    EXPECT_GT(branch * dot(out[i] - s.foot, s.across), 0.0);
    EXPECT_NEAR(squaredNorm(out[i] - s.foot), s.height_sq, 1e-12);
  }
  // The two solutions are mirror images across the centre line: their midpoint is the foot.
  EXPECT_TRUE(test::near((out[0] + out[1]) * 0.5, s.foot, 1e-12));
  EXPECT_GT(norm(out[0] - out[1]), 0.1);
}

TEST(CircleSphere, TangentSpheresTouchAtTheFootWithZeroHeight) {
  // Externally tangent: circle radius 5 about the origin, sphere radius 5 about (10, 0, 0).
  const Circle<double> c = flatCircle({0, 0, 0}, 5.0);
  const CircleSphereSetup<double> outside = circleSphereSetup(c, V{10, 0, 0}, 5.0);
  EXPECT_TRUE(test::near(outside.foot, {5, 0, 0}, 1e-15));
  EXPECT_EQ(outside.height_sq, 0.0);
  // Internally tangent: sphere radius 2 about (3, 0, 0) touches the circle at (5, 0, 0).
  const CircleSphereSetup<double> inside = circleSphereSetup(c, V{3, 0, 0}, 2.0);
  EXPECT_TRUE(test::near(inside.foot, {5, 0, 0}, 1e-15));
  EXPECT_NEAR(inside.height_sq, 0.0, 1e-14);
  // circleSphere needs a positive height: a touching sphere counts as not meeting (the limit
  // of a binding linkage, where the side of the centre line is undefined).
  V out{7, 7, 7};
  EXPECT_FALSE(circleSphere(c, V{10, 0, 0}, 5.0, 1, out));
  EXPECT_TRUE(test::near(out, {7, 7, 7}, 0.0));  // untouched
  // Just inside tangency both branches close on the touching point, sqrt(2 r eps)-ish apart.
  const double eps = 1e-8;
  V plus, minus;
  ASSERT_TRUE(circleSphere(c, V{10, 0, 0}, 5.0 + eps, 1, plus));
  ASSERT_TRUE(circleSphere(c, V{10, 0, 0}, 5.0 + eps, -1, minus));
  // The two circles x^2 + y^2 = 25 and (x - 10)^2 + y^2 = (5 + eps)^2 meet at
  // x = (125 - (5 + eps)^2) / 20, y = +-sqrt(25 - x^2) (about +-sqrt(5 eps)).
  const double x = (125.0 - (5.0 + eps) * (5.0 + eps)) / 20.0, y = std::sqrt(25.0 - x * x);
  EXPECT_NEAR(y, std::sqrt(5 * eps), 1e-9);
  EXPECT_TRUE(test::near(plus, {x, y, 0}, 1e-9));
  EXPECT_TRUE(test::near(minus, {x, -y, 0}, 1e-9));
}

TEST(CircleSphere, NotMeetingInEveryWayReturnsFalseNotNaN) {
  const Circle<double> c = flatCircle({0, 0, 0}, 5.0);
  V out;
  EXPECT_FALSE(circleSphere(c, V{20, 0, 0}, 5.0, 1, out));   // too far apart in the plane
  EXPECT_FALSE(circleSphere(c, V{0.5, 0, 0}, 1.0, 1, out));  // inside the circle, too small
  EXPECT_FALSE(circleSphere(c, V{0.5, 0, 0}, 20.0, 1, out)); // swallows the circle whole
  EXPECT_FALSE(circleSphere(c, V{5, 0, 6}, 5.0, 1, out));    // misses the circle's plane
  // Centred on the axis: every point of the circle or none, no side to choose.
  EXPECT_FALSE(circleSphere(c, V{0, 0, 3}, 5.0, 1, out));
  EXPECT_FALSE(circleSphere(c, V{0, 0, 0}, 5.0, -1, out));
  // The setup says how far from meeting: the squared height is negative.
  EXPECT_LT(circleSphereSetup(c, V{20, 0, 0}, 5.0).height_sq, 0.0);
  EXPECT_LT(circleSphereSetup(c, V{5, 0, 6}, 5.0).height_sq, 0.0);
}

TEST(CircleSphere, JetDerivativesMatchCentralDifferences) {
  using J = ceres::Jet<double, 4>;
  const Circle<double> cd = rotationCircle<double>({0.5, -1, 0.2}, {1.5, 0.8, -0.6}, {3, 2, 1});
  const Circle<J> cj{cd.centre.valuesAs<J>(), cd.normal.valuesAs<J>(), cd.u.valuesAs<J>(), cd.v.valuesAs<J>(),
                     J(cd.radius, 3)};
  const double xs[3] = {2.1, 3.4, -0.7}, radius = 2.5;
  const Vec3<J> centre{J(xs[0], 0), J(xs[1], 1), J(xs[2], 2)};
  Vec3<J> out;
  ASSERT_TRUE(circleSphere(cj, centre, J(radius), 1, out));
  const double h = 1e-6;
  for (int k = 0; k < 4; ++k) {
    double up[4] = {xs[0], xs[1], xs[2], cd.radius}, down[4] = {xs[0], xs[1], xs[2], cd.radius};
    up[k] += h;
    down[k] -= h;
    Circle<double> cu = cd, cm = cd;
    cu.radius = up[3];
    cm.radius = down[3];
    V pu, pm;
    ASSERT_TRUE(circleSphere(cu, V{up[0], up[1], up[2]}, radius, 1, pu));
    ASSERT_TRUE(circleSphere(cm, V{down[0], down[1], down[2]}, radius, 1, pm));
    const V fd = (pu - pm) / (2 * h);
    EXPECT_NEAR(out.x.v[k], fd.x, 1e-7) << k;
    EXPECT_NEAR(out.y.v[k], fd.y, 1e-7) << k;
    EXPECT_NEAR(out.z.v[k], fd.z, 1e-7) << k;
  }
}

TEST(Plane, ThroughThreePoints) {
  const Plane<double> p = planeThrough<double>({1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  EXPECT_TRUE(test::near(p.normal, {1, 1, 1}, 0.0));  // (b - a) x (c - a), not normalised
  EXPECT_EQ(p.offset, 1.0);
  // Order flips the normal (and the offset with it); the plane is the same.
  const Plane<double> q = planeThrough<double>({1, 0, 0}, {0, 0, 1}, {0, 1, 0});
  EXPECT_TRUE(test::near(q.normal, {-1, -1, -1}, 0.0));
  EXPECT_EQ(q.offset, -1.0);
  // A horizontal plane at y = 4 through an arm's pivots and outer joint.
  const Plane<double> arm = planeThrough<double>({5, 4, 6}, {5, 4, -6}, {20, 4, 0});
  EXPECT_EQ(arm.normal.x, 0.0);
  EXPECT_EQ(arm.normal.z, 0.0);
  EXPECT_NEAR(arm.offset / arm.normal.y, 4.0, 1e-15);
}

TEST(Homogeneous, JoinOfPointsIsTheirLineAndOfLinesTheirPoint) {
  // The line through (0, 0) and (1, 1): -x + y = 0.
  const Homogeneous2<double> line = join(point2(0.0, 0.0), point2(1.0, 1.0));
  EXPECT_EQ(line.x, -1.0);
  EXPECT_EQ(line.y, 1.0);
  EXPECT_EQ(line.w, 0.0);
  // x = 2 and y = 3 meet at (2, 3).
  const Homogeneous2<double> p = join(Homogeneous2<double>{1, 0, -2}, Homogeneous2<double>{0, 1, -3});
  ASSERT_NE(p.w, 0.0);
  EXPECT_DOUBLE_EQ(p.x / p.w, 2.0);
  EXPECT_DOUBLE_EQ(p.y / p.w, 3.0);
  EXPECT_FALSE(isFarOrInfinite(p, kFarAway));
  // Two skew lines y = 2x + 1 and y = -x + 4 meet at (1, 3).
  const Homogeneous2<double> q = join(Homogeneous2<double>{2, -1, 1}, Homogeneous2<double>{-1, -1, 4});
  EXPECT_DOUBLE_EQ(q.x / q.w, 1.0);
  EXPECT_DOUBLE_EQ(q.y / q.w, 3.0);
}

TEST(Homogeneous, ParallelLinesMeetAtInfinityInTheirDirection) {
  // x = 2 and x = 5: w = 0, direction (0, +-1).
  const Homogeneous2<double> p = join(Homogeneous2<double>{1, 0, -2}, Homogeneous2<double>{1, 0, -5});
  EXPECT_EQ(p.w, 0.0);
  EXPECT_EQ(p.x, 0.0);
  EXPECT_NE(p.y, 0.0);
  EXPECT_TRUE(isFarOrInfinite(p, kFarAway));
  // Nearly parallel: x = 2 and x - e y = 5 meet at y = -3 / e; beyond kFarAway it counts as at
  // infinity, within it it is a point.
  auto meet = [](double e) { return join(Homogeneous2<double>{1, 0, -2}, Homogeneous2<double>{1, -e, -5}); };
  const Homogeneous2<double> near_ = meet(1e-8), far_ = meet(1e-10);
  EXPECT_NEAR(near_.y / near_.w, -3e8, 1e-2);
  EXPECT_FALSE(isFarOrInfinite(near_, kFarAway));
  EXPECT_NEAR(far_.y / far_.w, -3e10, 1.0);
  EXPECT_TRUE(isFarOrInfinite(far_, kFarAway));
}

TEST(Homogeneous, FarAwayIsADistanceFromTheOriginIndependentOfScale) {
  for (double k : {1.0, -1.0, 1e-6, -3e5}) {
    auto scaled = [k](double x, double y, double w) { return Homogeneous2<double>{k * x, k * y, k * w}; };
    EXPECT_FALSE(isFarOrInfinite(scaled(0.999 * kFarAway, 0, 1), kFarAway)) << k;
    EXPECT_TRUE(isFarOrInfinite(scaled(1.001 * kFarAway, 0, 1), kFarAway)) << k;
    EXPECT_FALSE(isFarOrInfinite(scaled(0.6 * 0.999 * kFarAway, 0.8 * 0.999 * kFarAway, 1), kFarAway)) << k;
    EXPECT_TRUE(isFarOrInfinite(scaled(0.6 * 1.001 * kFarAway, -0.8 * 1.001 * kFarAway, 1), kFarAway)) << k;
    EXPECT_TRUE(isFarOrInfinite(scaled(3, -4, 0), kFarAway)) << k;  // at infinity
  }
  // Exactly on the boundary (distance 5 from the origin, far = 5) counts as far.
  EXPECT_TRUE(isFarOrInfinite(Homogeneous2<double>{3, 4, 1}, 5.0));
  EXPECT_TRUE(isFarOrInfinite(Homogeneous2<double>{-3, -4, -1}, 5.0));
  EXPECT_FALSE(isFarOrInfinite(Homogeneous2<double>{3, 4, 1}, 5.0 + 1e-9));
  // The origin is near.
  EXPECT_FALSE(isFarOrInfinite(Homogeneous2<double>{0, 0, 1}, kFarAway));
}

TEST(Mirror, TheCentrePlaneFlipsOnlyX) {
  EXPECT_TRUE(test::near(mirrored(V{1.5, -2, 3}), {-1.5, -2, 3}, 0.0));
  const Homogeneous2<double> p = mirroredX(Homogeneous2<double>{2, 3, 4});
  EXPECT_EQ(p.x, -2.0);
  EXPECT_EQ(p.y, 3.0);
  EXPECT_EQ(p.w, 4.0);
  // Mirroring the line through two points gives the line through their mirror images (up to scale).
  const Homogeneous2<double> a = point2(1.0, 2.0), b = point2(4.0, -1.0);
  const Homogeneous2<double> line = join(a, b), image = join(mirroredX(a), mirroredX(b));
  EXPECT_DOUBLE_EQ(image.x, line.x);
  EXPECT_DOUBLE_EQ(image.y, -line.y);
  EXPECT_DOUBLE_EQ(image.w, -line.w);
}

TEST(LowestPoint, LevelGroundFormEqualsTheGeneralForm) {
  // A wheel of radius 8 cambered 10 deg in the front view and toed 3 deg: its lowest point is
  // straight below the centre in the wheel plane: y = W.y - r cos(camber).
  const double camber = 10 * kRadiansPerDegree, toe = 3 * kRadiansPerDegree;
  const V s{std::cos(camber) * std::cos(toe), -std::sin(camber), std::cos(camber) * std::sin(toe)};
  const V w{22, 8, 1};
  const V level = lowestPointOnLevelGround(w, s, 8.0);
  EXPECT_TRUE(test::near(level, lowestPoint(w, s, 8.0, V{0, 1, 0}), 1e-13));
  EXPECT_NEAR(level.y, 8.0 - 8.0 * std::cos(camber), 1e-13);
  EXPECT_NEAR(norm(level - w), 8.0, 1e-13);
  EXPECT_NEAR(dot(level - w, s), 0.0, 1e-13);
}

}  // namespace
}  // namespace slasim

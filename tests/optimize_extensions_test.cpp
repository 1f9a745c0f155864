// The optimizer's packaging constraints: an active constraint, exact constraint gradients, bad
// input. (Robust targets are in robust_test.cpp, trade-off fronts in pareto_test.cpp.)
#include <cmath>

#include <ceres/jet.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "slasim/io/input_error.hpp"
#include "slasim/io/targets_reader.hpp"
#include "slasim/jet.hpp"
#include "slasim/objective.hpp"
#include "slasim/optimize.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using nlohmann::json;
using P = HardPoint;

Problem targetsFile(const std::string& name, const std::string& design = "fsae_baseline") {
  return io::readProblem(test::example(design), test::sourcePath("targets/" + name + ".json"));
}

TEST(Constraints, AnActiveConstraintHoldsTheOptimumOnItsBoundary) {
  // The plain optimum of the seed's goals puts the upper ball joint outside the rim's 5.5 in
  // (6.0 in less 0.5 in of clearance); with the constraint it sits on that limit.
  const Problem plain = targetsFile("fsae_improved");
  const Problem packed = targetsFile("fsae_packaging");
  ASSERT_EQ(packed.constraints.size(), 3u);
  const OptimizeResult free = optimize(plain, {});
  ASSERT_TRUE(free.all_met);
  Problem check = packed;
  check.variables = plain.variables;
  EXPECT_LT(constraintMargins(check, free.x)[0], -0.1);  // the free optimum violates inside_wheel
  const OptimizeResult r = optimize(packed, {});
  ASSERT_TRUE(r.all_met);
  EXPECT_TRUE(r.constraint_met[0]);
  EXPECT_NEAR(r.result_margins[0], 0.0, 2e-3);  // on the boundary (the search keeps a 1e-3 in margin)
  EXPECT_GT(r.result_margins[1], 0.0);
  EXPECT_GT(r.result_margins[2], 0.0);
}

TEST(Constraints, RowGradientsMatchCentralDifferences) {
  // One constraint of every type on the baseline, every row differentiated through the Jets.
  Problem p = targetsFile("fsae_packaging");
  const Design& d = p.design;
  Constraint plane;
  plane.type = ConstraintType::OnPlane;
  plane.points = {P::UpperFrontInner, P::UpperRearInner};
  plane.origin = d.hardpoints[P::UpperFrontInner];
  plane.normal = normalized(Vec3<double>{1.0, 0.2, 0.0});
  Constraint apart;
  apart.type = ConstraintType::MaxDistance;
  apart.points = {P::TieRodInner, P::LowerFrontInner};
  apart.value = 6.0;
  Constraint tie;
  tie.type = ConstraintType::JointAngle;
  tie.points = {P::TieRodOuter};
  tie.value = 30.0;
  p.constraints.push_back(plane);
  p.constraints.push_back(apart);
  p.constraints.push_back(tie);
  const std::vector<double> x0 = p.start();
  using J = ceres::Jet<double, 11>;
  ASSERT_EQ(x0.size(), 11u);
  std::vector<J> xj(x0.size());
  for (std::size_t i = 0; i < x0.size(); ++i) xj[i] = J(x0[i], static_cast<int>(i));
  TargetValues<J> vj;
  ASSERT_EQ(evaluateTargets(p, xj.data(), vj), Feasibility::Ok);
  ASSERT_EQ(vj.constraints.size(), 6u);
  const double h = 1e-6;
  for (std::size_t i = 0; i < x0.size(); ++i) {
    std::vector<double> up = x0, down = x0;
    up[i] += h;
    down[i] -= h;
    TargetValues<double> vu, vd;
    ASSERT_EQ(evaluateTargets(p, up.data(), vu), Feasibility::Ok);
    ASSERT_EQ(evaluateTargets(p, down.data(), vd), Feasibility::Ok);
    for (std::size_t c = 0; c < vj.constraints.size(); ++c)
      for (std::size_t r = 0; r < vj.constraints[c].size(); ++r) {
        const double fd = (vu.constraints[c][r] - vd.constraints[c][r]) / (2 * h);
        EXPECT_NEAR(vj.constraints[c][r].v[static_cast<int>(i)], fd, 1e-5 * (1.0 + std::abs(fd)))
            << p.constraints[c].label() << " row " << r << " d/d " << p.variables[i].label;
      }
  }
  // The joint rows: one per heave and steer position, zero articulation at ride height.
  EXPECT_EQ(vj.constraints[2].size(), 51u + 41u);
  EXPECT_NEAR(vj.constraints[2][25].a, std::cos(20.0 * M_PI / 180.0) - 1.0, 1e-12);
}

std::string targetsError(const json& t, const std::string& design = "fsae_baseline") {
  try {
    io::parseProblem(test::example(design), t.dump(), "t.json");
  } catch (const io::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an error";
  return "";
}

TEST(Constraints, BadInput) {
  const json base = json::parse(R"({"units": "in", "frame": "slasim",
    "variables": [{"point": "upper_outer", "axis": "y", "range": 1.0}],
    "targets": [{"metric": "camber", "statistic": "gain", "value": -2.0, "tolerance": 0.02}]})");
  auto with = [&](const json& c) {
    json t = base;
    t["constraints"] = {c};
    return t;
  };
  EXPECT_CONTAINS(targetsError(with({{"type", "inside_rim"}})), "t.json: constraints[0].type: \"inside_rim\" is not one of");
  EXPECT_CONTAINS(targetsError(with({{"type", "min_distance"}, {"points", {"upper_outer", "upper_ball"}}, {"value", 9}})),
                  "t.json: constraints[0].points[1]: unknown hard point \"upper_ball\"");
  EXPECT_CONTAINS(targetsError(with({{"type", "min_distance"}, {"points", {"upper_outer", "rod.outer"}}, {"value", 9}})),
                  "constraints[0].points[1]: the design has no rod.outer");
  EXPECT_CONTAINS(targetsError(with({{"type", "on_plane"}, {"points", {"upper_front_inner"}}, {"origin", {8.27, 0, 0}}, {"normal", {0, 0, 0}}})),
                  "t.json: constraints[0].normal: is zero");
  EXPECT_CONTAINS(targetsError(with({{"type", "on_plane"}, {"points", {"upper_front_inner"}}, {"origin", {9.0, 0, 0}}, {"normal", {1, 0, 0}}})),
                  "constraints[0].points[0]: upper_front_inner lies -0.73 in off the plane");
  EXPECT_CONTAINS(targetsError(with({{"type", "inside_wheel"}, {"points", {"upper_outer"}}, {"clearance", 7.0}})),
                  "constraints[0]: leaves no room: the rim's 6 in less the clearance is not positive");
  EXPECT_CONTAINS(targetsError(with({{"type", "inside_wheel"}, {"points", {"upper_outer"}}}), "rear_inboard_drive"),
                  "constraints[0]: inside_wheel needs the rim's inner radius: set vehicle.rim_radius");
  EXPECT_CONTAINS(targetsError(with({{"type", "inside_wheel"}, {"points", {"upper_front_inner"}}})),
                  "constraints[0].points[0]: upper_front_inner is not a point of the knuckle");
  EXPECT_CONTAINS(targetsError(with({{"type", "joint_angle"}, {"point", "wheel_center"}, {"max", 20}})),
                  "constraints[0].point: wheel_center is not a ball joint");
  json robust = base;
  robust["targets"][0]["robust"] = {{"tolerance", 0.01}, {"quantile", 1.5}};
  EXPECT_CONTAINS(targetsError(robust), "t.json: targets[0].robust.quantile: must lie strictly between 0 and 1, not 1.5");
  robust["targets"][0]["robust"] = {{"tolerance", 0.0}};
  EXPECT_CONTAINS(targetsError(robust), "t.json: targets[0].robust.tolerance: must be positive, not 0");
}

}  // namespace
}  // namespace slasim

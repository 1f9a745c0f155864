// The optimizer's packaging constraints and trade-off fronts: an active constraint, exact
// constraint gradients, an analytic front traced within 1 %. (Robust targets are in robust_test.cpp.)
#include <cmath>

#include <ceres/jet.h>
#include <algorithm>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/input_error.hpp"
#include "io/targets_reader.hpp"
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

// The parallelogram with the contact patch's lateral place c and the wheel centre's height w
// free: camber a = atan((22 - c) / w), scrub b = c - 20 (the kingpin is vertical at x = 20).
// Holding a, the least scrub is b = 2 - w tan(a) with w as large as the bounds allow (c must stay
// in [21, 23]): the front b(a) = 2 - 7 tan a (a < 0), 2 - 9 tan a (0 <= a <= atan 1/9), 1 above.
double analyticFront(double a_deg) {
  const double t = std::tan(a_deg * M_PI / 180.0);
  if (t < 0.0) return 2.0 - 7.0 * t;
  return std::max(1.0, 2.0 - 9.0 * t);
}

Problem analyticFrontProblem() {
  Problem p;
  p.design = test::parallelogram();
  p.design.analysis.travel = 2.0;
  p.design.analysis.steps = 4;
  Variable c{P::ContactPatch, 0, 21.0, 23.0, "contact_patch.x", {}};
  Variable w{P::WheelCenter, 1, 7.0, 9.0, "wheel_center.y", {}};
  p.variables = {c, w};
  Target camber;
  camber.metric = Metric::Camber;
  camber.value = 0.0;
  camber.tolerance = 30.0;  // held by the front
  Target scrub;
  scrub.metric = Metric::ScrubRadius;
  scrub.max = 5.0;  // minimised by the front
  p.targets = {camber, scrub};
  return p;
}

TEST(Pareto, TracesAnAnalyticFrontWithinOnePercent) {
  const Problem p = analyticFrontProblem();
  const ParetoFront f = paretoFront(p, 0, 1, 9, {});
  EXPECT_NEAR(f.a_min, -std::atan(1.0 / 7.0) * 180.0 / M_PI, 1e-3);
  EXPECT_NEAR(f.a_max, std::atan(1.0 / 7.0) * 180.0 / M_PI, 1e-3);
  ASSERT_EQ(f.points.size(), 9u);
  for (const ParetoPoint& pt : f.points) {
    EXPECT_TRUE(pt.met);
    EXPECT_NEAR(pt.b, analyticFront(pt.a), 0.01 * analyticFront(pt.a)) << "at A = " << pt.a;
  }
  for (std::size_t k = 1; k < f.points.size(); ++k) EXPECT_LT(f.points[k - 1].a, f.points[k].a);
}

TEST(Pareto, ReportsOneRunAndStopsAtThePointsReached) {
  const Problem p = analyticFrontProblem();
  // The whole front heard as one run: evaluations never go back, each report names its search.
  std::vector<std::string> stages;
  int last = 0;
  bool monotonic = true;
  OptimizeOptions o;
  o.progress = [&](const OptimizeProgress& r) {
    monotonic = monotonic && r.evaluations >= last;
    last = r.evaluations;
    stages.emplace_back(r.stage);
  };
  const ParetoFront whole = paretoFront(p, 0, 1, 5, o);
  EXPECT_FALSE(whole.cancelled);
  EXPECT_TRUE(monotonic);
  // The count runs on across the searches (the last report may precede a stage's last few).
  int total = 0, first_search = 0;
  for (const StageSummary& s : whole.stages) {
    total += s.evaluations;
    if (s.stage.rfind("feasible: ", 0) == 0) first_search += s.evaluations;
  }
  EXPECT_GT(last, first_search);
  EXPECT_LE(last, total);
  auto heard = [&](const std::string& prefix) {
    return std::any_of(stages.begin(), stages.end(), [&](const std::string& s) { return s.rfind(prefix, 0) == 0; });
  };
  EXPECT_TRUE(heard("feasible: "));
  EXPECT_TRUE(heard("range of A: "));
  EXPECT_TRUE(heard("point 5 of 5: "));

  // Stopped during the third point's search: the two points before it, and no more.
  bool stop = false;
  OptimizeOptions s;
  s.progress = [&](const OptimizeProgress& r) { stop = stop || std::string(r.stage).rfind("point 3 of 5: ", 0) == 0; };
  s.should_stop = [&] { return stop; };
  const ParetoFront cut = paretoFront(p, 0, 1, 5, s);
  EXPECT_TRUE(cut.cancelled);
  ASSERT_EQ(cut.points.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) EXPECT_NEAR(cut.points[k].a, whole.points[k].a, 1e-6);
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

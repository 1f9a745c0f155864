// Targets on the loads in the members (load_targets.hpp, "motion": "loads" in a targets file):
// read, evaluated as the loads analysis gives them, differentiated exactly, judged by the
// re-analysis, and refused where they cannot mean anything.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "slasim/io/input_error.hpp"
#include "slasim/io/study_inputs.hpp"
#include "slasim/io/targets_reader.hpp"
#include "slasim/jet.hpp"
#include "slasim/load_targets.hpp"
#include "slasim/objective.hpp"
#include "slasim/optimize.hpp"
#include "slasim/studies.hpp"
#include "test_support.hpp"

namespace slasim {
namespace {

using json = nlohmann::json;

json targetsWith(const json& target) {
  return {{"units", "design"},
          {"frame", "design"},
          {"variables", {{{"point", "rod.outer"}, {"axis", "x"}, {"range", 0.5}}, {{"point", "tie_rod_inner"}, {"axis", "y"}, {"range", 0.5}},
                         {{"point", "upper_outer"}, {"axis", "z"}, {"range", 0.5}}}},
          {"targets", {target, {{"metric", "camber"}, {"statistic", "gain"}, {"value", -1.2}, {"tolerance", 0.1}}}}};
}

Problem problemWith(const json& target, const Design& d = test::example("fsae_pushrod")) {
  return io::parseProblem(d, targetsWith(target).dump(), "t.json");
}

std::string refusal(const json& target, const Design& d = test::example("fsae_pushrod")) {
  try {
    problemWith(target, d);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << target.dump();
  return "";
}

TEST(LoadTargets, ATargetReadsAMembersForceOverTheSweepOfOneCase) {
  const Design d = test::example("fsae_pushrod");
  const Problem p = problemWith({{"motion", "loads"}, {"case", "combined 1 g + 1 g"}, {"metric", "tie_rod_force"}, {"statistic", "max_abs"},
                                 {"max", 100}});
  const Target& t = p.targets[0];
  ASSERT_TRUE(t.loads);
  EXPECT_EQ(t.label(), "loads.combined 1 g + 1 g.tie_rod_force.max_abs");
  EXPECT_EQ(t.ref().unit(d.units), "lbf");
  // Its value is the loads analysis's largest |tie-rod force| of that case.
  const Analysis a = analyze(d, AnalyzeOptions{0.0, kHeave});
  const LoadsResult r = analyzeLoads(d, a.corner, a.heave().sweep, d.loads, d.tubes);
  double largest = 0.0;
  for (const LoadPosition& lp : r.analysis.cases[3].positions) largest = std::max(largest, std::abs(lp.loads[Member::TieRod]));
  const std::optional<double> s = loadTargetStatistic(d, a, t);
  ASSERT_TRUE(s);
  EXPECT_NEAR(*s, largest, 1e-12);
  TargetValues<double> v;
  const std::vector<double> x = p.start();
  ASSERT_EQ(evaluateTargets(p, x.data(), v), Feasibility::Ok);
  EXPECT_NEAR(v.statistics[0], largest, 1e-12);
  // ... as the re-analysis judges it.
  EXPECT_NEAR(reanalyseTargets(p, x)[0], largest, 1e-12);

  // A targets file in millimetres gives its forces in N: 333.6 N is 75 lbf.
  json mm = targetsWith({{"motion", "loads"}, {"case", "bump 3 g"}, {"metric", "tie_rod_force"}, {"statistic", "min"}, {"min", -333.6166},
                         {"window", {-25.4, 25.4}}});
  mm["units"] = "mm";
  for (auto& v : mm["variables"]) v["range"] = 12.7;
  const Problem in_mm = io::parseProblem(d, mm.dump(), "mm.json");
  EXPECT_NEAR(*in_mm.targets[0].min, -75.0, 1e-4);
  EXPECT_NEAR(in_mm.targets[0].window->to, 1.0, 1e-12);
  EXPECT_EQ(in_mm.targets[0].ref().unit(Units::Millimetre), "N");

  // The spring's force is compression +; the pushrod's buckling factor is its tube's.
  const Problem q = problemWith({{"motion", "loads"}, {"case", "bump 3 g"}, {"metric", "spring_force"}, {"statistic", "static"}, {"min", 0}});
  EXPECT_NEAR(*loadTargetStatistic(d, a, q.targets[0]), r.analysis.cases[0].positions[a.heave().sweep.ride_index].loads.spring_force, 1e-12);
  const Problem b = problemWith({{"motion", "loads"}, {"case", "bump 3 g"}, {"metric", "rod_buckling_safety_factor"}, {"statistic", "min"},
                                 {"min", 3}});
  EXPECT_NEAR(*loadTargetStatistic(d, a, b.targets[0]), r.analysis.caseSummary(0, Member::Rod).buckling->value, 1e-9);
  EXPECT_EQ(b.targets[0].ref().unit(d.units), "");
}

TEST(LoadTargets, TheirJetsCarryExactDerivatives) {
  for (const json& target : {json{{"motion", "loads"}, {"case", "cornering 1.5 g"}, {"metric", "upper_front_force"}, {"statistic", "static"},
                                  {"value", 0}, {"tolerance", 1}},
                             json{{"motion", "loads"}, {"case", "bump 3 g"}, {"metric", "rod_force"}, {"statistic", "slope"}, {"max", 0}},
                             json{{"motion", "loads"}, {"case", "braking 1.5 g"}, {"metric", "rod_buckling_safety_factor"}, {"statistic", "min"},
                                  {"min", 1}, {"window", {-1, 1}}}}) {
    SCOPED_TRACE(target.dump());
    const Problem p = problemWith(target);
    const std::vector<double> x0 = p.start();
    using J = ceres::Jet<double, 3>;
    std::vector<J> xj(x0.size());
    for (std::size_t i = 0; i < x0.size(); ++i) xj[i] = J(x0[i], static_cast<int>(i));
    TargetValues<J> vj;
    ASSERT_EQ(evaluateTargets(p, xj.data(), vj), Feasibility::Ok);
    const double h = 1e-6;
    for (std::size_t i = 0; i < x0.size(); ++i) {
      std::vector<double> up = x0, down = x0;
      up[i] += h;
      down[i] -= h;
      TargetValues<double> vu, vd;
      ASSERT_EQ(evaluateTargets(p, up.data(), vu), Feasibility::Ok);
      ASSERT_EQ(evaluateTargets(p, down.data(), vd), Feasibility::Ok);
      const double fd = (vu.statistics[0] - vd.statistics[0]) / (2 * h);
      EXPECT_NEAR(vj.statistics[0].v[static_cast<int>(i)], fd, 1e-5 * (1.0 + std::abs(fd))) << p.variables[i].label;
    }
  }
}

// The example with its cornering case also on the steer and the roll sweep.
Design withSteerAndRollCases() {
  Design d = test::example("fsae_pushrod");
  LoadCase steered = d.loads[1], rolled = d.loads[1];
  steered.name = "cornering, steered";
  steered.motion = Motion::Steer;
  rolled.name = "cornering, rolled";
  rolled.motion = Motion::Roll;
  d.loads.push_back(steered);
  d.loads.push_back(rolled);
  return d;
}

TEST(LoadTargets, ATargetOnASteerOrRollCaseReadsThatSweepWithExactDerivatives) {
  const Design d = withSteerAndRollCases();
  const Analysis a = analyze(d);
  LoadSweeps sweeps{};
  for (const MotionResult& m : a.motions) sweeps[static_cast<int>(m.motion())] = &m.sweep;
  const LoadsResult r = analyzeLoads(d, a.corner, sweeps, d.loads, d.tubes);
  ASSERT_FALSE(r.problem);
  // Over the steer sweep: the largest |tie-rod force| of the steered case, at every rack.
  const Problem steer = problemWith({{"motion", "loads"}, {"case", "cornering, steered"}, {"metric", "tie_rod_force"}, {"statistic", "max_abs"},
                                     {"max", 100}},
                                    d);
  EXPECT_EQ(steer.targets[0].motion, Motion::Steer);
  double largest = 0.0;
  for (const LoadPosition& lp : r.analysis.cases[4].positions) largest = std::max(largest, std::abs(lp.loads[Member::TieRod]));
  ASSERT_EQ(r.analysis.cases[4].positions.size(), a.result(Motion::Steer)->sweep.positions.size());
  EXPECT_NEAR(*loadTargetStatistic(d, a, steer.targets[0]), largest, 1e-12);
  TargetValues<double> v;
  const std::vector<double> x = steer.start();
  ASSERT_EQ(evaluateTargets(steer, x.data(), v), Feasibility::Ok);
  EXPECT_NEAR(v.statistics[0], largest, 1e-12);
  EXPECT_GT(largest, 80.0);  // the steered wheel's tie rod carries more than the heave case's 53.8 lbf
  // Over the roll sweep: the drop link's slope per degree in a window of roll angle.
  const Problem roll = problemWith({{"motion", "loads"}, {"case", "cornering, rolled"}, {"metric", "drop_link_force"}, {"statistic", "slope"},
                                    {"max", 0}, {"window", {-1, 1}}},
                                   d);
  EXPECT_EQ(roll.targets[0].ref().unit(d.units), "lbf/deg");
  EXPECT_EQ(roll.targets[0].window->to, 1.0);
  EXPECT_CONTAINS(refusal({{"motion", "loads"}, {"case", "cornering, rolled"}, {"metric", "drop_link_force"}, {"statistic", "max"},
                           {"max", 0}, {"window", {-4, 1}}},
                          d),
                  "targets[0].window: [-4, 1] lies outside the roll angle [-3, 3] deg");
  for (const Problem* p : {&steer, &roll}) {
    SCOPED_TRACE(p->targets[0].label());
    const std::vector<double> x0 = p->start();
    using J = ceres::Jet<double, 3>;
    std::vector<J> xj(x0.size());
    for (std::size_t i = 0; i < x0.size(); ++i) xj[i] = J(x0[i], static_cast<int>(i));
    TargetValues<J> vj;
    ASSERT_EQ(evaluateTargets(*p, xj.data(), vj), Feasibility::Ok);
    const double h = 1e-6;
    for (std::size_t i = 0; i < x0.size(); ++i) {
      std::vector<double> up = x0, down = x0;
      up[i] += h;
      down[i] -= h;
      TargetValues<double> vu, vd;
      ASSERT_EQ(evaluateTargets(*p, up.data(), vu), Feasibility::Ok);
      ASSERT_EQ(evaluateTargets(*p, down.data(), vd), Feasibility::Ok);
      const double fd = (vu.statistics[0] - vd.statistics[0]) / (2 * h);
      EXPECT_NEAR(vj.statistics[0].v[static_cast<int>(i)], fd, 1e-5 * (1.0 + std::abs(fd))) << p->variables[i].label;
    }
  }
}

TEST(LoadTargets, OptimizeKeepsTheTieRodUnderItsRating) {
  // The tie rod's largest load in the combined case (82.5 lbf) held under 75 lbf while the camber
  // gain stays where it is: met, and judged so by the re-analysis.
  const Problem p = problemWith({{"motion", "loads"}, {"case", "combined 1 g + 1 g"}, {"metric", "tie_rod_force"}, {"statistic", "max_abs"},
                                 {"max", 75}});
  OptimizeOptions o;
  o.seed = 1;
  const OptimizeResult r = optimize(p, o);
  EXPECT_TRUE(r.all_met) << r.result_statistics[0] << " " << r.result_statistics[1];
  EXPECT_LE(reanalyseTargets(p, r.x)[0], 75.0 + 1e-9);
  EXPECT_GT(reanalyseTargets(p, p.start())[0], 80.0);
}

TEST(LoadTargets, SensitivityGivesTheExactDerivativesOfMemberLoads) {
  // `--metrics loads.CASE.METRIC.STATISTIC` (a case's name may hold dots), every coordinate's
  // exact derivative against a central difference of the re-analysed loads.
  const Design d = test::example("fsae_pushrod");
  const std::vector<StatisticRef> refs =
      io::parseStatisticList("loads.cornering 1.5 g.tie_rod_force.max_abs,loads.bump 3 g.spring_force.static", d, "--metrics");
  ASSERT_EQ(refs.size(), 2u);
  EXPECT_EQ(refs[0].label(), "loads.cornering 1.5 g.tie_rod_force.max_abs");
  Feasibility why = Feasibility::Ok;
  const std::optional<Sensitivity> s = sensitivity(d, refs, &why);
  ASSERT_TRUE(s) << describe(why);
  const double h = 1e-6;
  for (std::size_t c = 0; c < s->variables.size(); c += 7) {  // a spread of the 60 coordinates
    const Variable& v = s->variables[c];
    for (std::size_t i = 0; i < refs.size(); ++i) {
      Target t;
      t.statistic = refs[i].statistic;
      t.loads = refs[i].loads;
      const auto at = [&](double dx) {
        Design moved = d;
        moved.hardpoints.coordinate(v.point, v.axis) += dx;
        if (v.point == HardPoint::WheelCenter && v.axis == 2) moved.hardpoints.coordinate(HardPoint::ContactPatch, 2) += dx;
        return *loadTargetStatistic(moved, analyze(moved, AnalyzeOptions{0.0, kHeave}), t);
      };
      const double fd = (at(h) - at(-h)) / (2 * h);
      EXPECT_NEAR(s->jacobian[i][c], fd, 1e-5 * (1.0 + std::abs(fd))) << refs[i].label() << " d/d " << s->coordinates[c];
    }
  }
}

TEST(LoadTargets, TheyAreRefusedWhereTheyMeanNothing) {
  const json base = {{"motion", "loads"}, {"case", "bump 3 g"}, {"metric", "tie_rod_force"}, {"statistic", "max"}, {"max", 100}};
  const auto with = [&](const char* key, const json& v) {
    json t = base;
    t[key] = v;
    return t;
  };
  EXPECT_CONTAINS(refusal(with("case", "pothole")), "t.json: targets[0].case: \"pothole\" is not a load case of the design (its cases: \"bump 3 g\"");
  EXPECT_CONTAINS(refusal(with("metric", "lower_front_force")), "t.json: targets[0].metric: unknown loads metric \"lower_front_force\"");
  EXPECT_CONTAINS(refusal(with("metric", "spring_buckling_safety_factor")), "targets[0].metric: spring_buckling_safety_factor needs a tube");
  EXPECT_CONTAINS(refusal(with("statistic", "gain")), "t.json: targets[0].statistic: ");
  EXPECT_CONTAINS(refusal(with("robust", json{{"tolerance", 0.01}, {"quantile", 1.5}})),
                  "targets[0].robust.quantile: must lie strictly between 0 and 1, not 1.5");
  EXPECT_CONTAINS(refusal(with("max", 1e9)), "targets[0].max: 1e+09 lbf lies outside the plausible");
  EXPECT_CONTAINS(refusal(with("window", {-3, 1})), "targets[0].window: [-3, 1] lies outside the travel [-2, 2] in");
  Design no_cases = test::example("fsae_pushrod");
  no_cases.loads.clear();
  EXPECT_CONTAINS(refusal(base, no_cases), "targets[0].motion: a loads target needs a design with load cases");
  Design no_tubes = test::example("fsae_pushrod");
  no_tubes.tubes = {};
  EXPECT_CONTAINS(refusal(with("metric", "rod_buckling_safety_factor"), no_tubes), "rod_buckling_safety_factor needs a tube for rod");
}

}  // namespace
}  // namespace slasim

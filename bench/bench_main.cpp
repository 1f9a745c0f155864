// slasim_bench: speed of the kinematics core. Figures go in the README with the machine.
#include <benchmark/benchmark.h>

#include <string>

#include "slasim/io/design_reader.hpp"
#include "slasim/report/design_plots.hpp"
#include "slasim/report/html_report.hpp"
#include "slasim/analysis.hpp"
#include "slasim/gains.hpp"
#include "slasim/jet.hpp"
#include "slasim/loads_analysis.hpp"
#include "slasim/objective.hpp"
#include "slasim/optimize.hpp"
#include "slasim/studies.hpp"
#include "slasim/io/targets_reader.hpp"
#include "slasim/io/vehicle_reader.hpp"
#include "slasim/vehicle_analysis.hpp"

namespace {

using namespace slasim;

const Design& baseline() {
  static const Design d = io::readDesign(std::string(SLASIM_SOURCE_DIR) + "/examples/fsae_baseline.json");
  return d;
}

// A full 51-position sweep with every metric, the exact ride-height gains and the cornering
// roll centre: everything `slasim analyze` computes.
void BM_AnalyzeBaseline51(benchmark::State& state) {
  const Design& d = baseline();
  for (auto _ : state) {
    Analysis a = analyze(d, AnalyzeOptions{0.0, kHeave});
    benchmark::DoNotOptimize(a.heave().sweep.positions.data());
  }
}
BENCHMARK(BM_AnalyzeBaseline51)->Unit(benchmark::kMicrosecond);

// Everything `slasim analyze` computes for the baseline: heave, steer (41 rack positions) and
// roll (21 positions), each with its exact gains.
void BM_AnalyzeAllMotions(benchmark::State& state) {
  const Design& d = baseline();
  for (auto _ : state) {
    Analysis a = analyze(d);
    benchmark::DoNotOptimize(a.heave().sweep.positions.data());
  }
}
BENCHMARK(BM_AnalyzeAllMotions)->Unit(benchmark::kMicrosecond);

// The parts of an analysis: each motion's sweep alone (every metric at every position, the
// kinematic roll centre included), the exact gains alone.
void BM_HeaveSweep51(benchmark::State& state) {
  const Design& d = baseline();
  const Corner<double> c = makeCorner(d.hardpoints, d.layout);
  for (auto _ : state) {
    Sweep s = sweepOf(Motion::Heave, c, d);
    benchmark::DoNotOptimize(s.positions.data());
  }
}
BENCHMARK(BM_HeaveSweep51)->Unit(benchmark::kMicrosecond);

// The same sweep of examples/fsae_pushrod.json: the rod, rocker, spring and anti-roll bar solved
// at every position, with the motion ratio and wheel rate.
void BM_HeaveSweep51Actuation(benchmark::State& state) {
  static const Design d = io::readDesign(std::string(SLASIM_SOURCE_DIR) + "/examples/fsae_pushrod.json");
  const Corner<double> c = makeCorner(d.hardpoints, d.layout);
  for (auto _ : state) {
    Sweep s = sweepOf(Motion::Heave, c, d);
    benchmark::DoNotOptimize(s.positions.data());
  }
}
BENCHMARK(BM_HeaveSweep51Actuation)->Unit(benchmark::kMicrosecond);

// The same sweep of examples/macpherson_front.json: a MacPherson strut with its spring on the
// strut, every metric (the motion ratio and wheel rate along the strut) at every position; over
// the example's own travel (160 mm, a road car's) and over the double wishbone's (101.6 mm, 4 in).
void BM_HeaveSweep51Strut(benchmark::State& state) {
  static const Design d = io::readDesign(std::string(SLASIM_SOURCE_DIR) + "/examples/macpherson_front.json");
  const Corner<double> c = makeCorner(d.hardpoints, d.layout);
  Design d51 = d;
  d51.analysis.steps = 25;  // 51 positions, as the double wishbone's
  d51.analysis.travel = state.range(0) / 10.0;
  for (auto _ : state) {
    Sweep s = sweepOf(Motion::Heave, c, d51);
    benchmark::DoNotOptimize(s.positions.data());
  }
}
BENCHMARK(BM_HeaveSweep51Strut)->Unit(benchmark::kMicrosecond)->ArgName("travel_tenths_mm")->Arg(1600)->Arg(1016);

// The loads of one case (examples/fsae_pushrod.json's 3 g bump) at the 51 positions of a heave
// sweep solved beforehand: the knuckle's, the lower arm's and the rocker's equilibrium, the tubes'
// stress and buckling, each member's worst. What `slasim loads` adds to the sweep per case.
void BM_LoadsOneCase51(benchmark::State& state) {
  static const Design d = io::readDesign(std::string(SLASIM_SOURCE_DIR) + "/examples/fsae_pushrod.json");
  const Corner<double> c = makeCorner(d.hardpoints, d.layout);
  const Sweep s = sweepOf(Motion::Heave, c, d);
  const std::vector<LoadCase> one = {d.loads.front()};
  for (auto _ : state) {
    LoadsResult r = analyzeLoads(d, c, s, one, d.tubes);
    benchmark::DoNotOptimize(r.analysis.cases.data());
  }
}
BENCHMARK(BM_LoadsOneCase51)->Unit(benchmark::kMicrosecond);

// The equilibrium alone at those 51 positions (solveMemberLoads), nothing stored.
void BM_MemberLoads51(benchmark::State& state) {
  static const Design d = io::readDesign(std::string(SLASIM_SOURCE_DIR) + "/examples/fsae_pushrod.json");
  const Corner<double> c = makeCorner(d.hardpoints, d.layout);
  const Sweep s = sweepOf(Motion::Heave, c, d);
  const LoadCase& bump = d.loads.front();
  for (auto _ : state) {
    double sum = 0.0;
    for (const SweepPosition& p : s.positions) {
      MemberLoads<double> l;
      solveMemberLoads(c, p.pose(), appliedLoad(p.pose(), bump.force, bump.moment, false), l);
      sum += l.spring_force;
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_MemberLoads51)->Unit(benchmark::kMicrosecond);

void BM_SteerSweep41(benchmark::State& state) {
  const Design& d = baseline();
  const Corner<double> c = makeCorner(d.hardpoints, d.layout);
  for (auto _ : state) {
    Sweep s = sweepOf(Motion::Steer, c, d);
    benchmark::DoNotOptimize(s.positions.data());
  }
}
BENCHMARK(BM_SteerSweep41)->Unit(benchmark::kMicrosecond);

void BM_RollSweep21(benchmark::State& state) {
  const Design& d = baseline();
  const Corner<double> c = makeCorner(d.hardpoints, d.layout);
  for (auto _ : state) {
    Sweep s = sweepOf(Motion::Roll, c, d);
    benchmark::DoNotOptimize(s.positions.data());
  }
}
BENCHMARK(BM_RollSweep21)->Unit(benchmark::kMicrosecond);

// The whole car (examples/fsae_car.json): its body's 21-position roll, four wheels each solved on
// the ground with every heave metric and spring value, against one axle's own 21-position roll
// sweep (the car's front axle, its spring linkage and bar included).
const VehicleDesign& car() {
  static const VehicleDesign v = io::readVehicle(std::string(SLASIM_SOURCE_DIR) + "/examples/fsae_car.json");
  return v;
}

void BM_CarRollSweep21(benchmark::State& state) {
  const VehicleDesign& v = car();
  const Corner<double> front = makeCorner(v.front.hardpoints, v.front.layout), rear = makeCorner(v.rear.hardpoints, v.rear.layout);
  for (auto _ : state) {
    BodyMotionResult r = runBodyMotion(v, front, rear, BodyMotionKind::Roll, 3.0, 10);
    benchmark::DoNotOptimize(r.positions.data());
  }
}
BENCHMARK(BM_CarRollSweep21)->Unit(benchmark::kMicrosecond);

void BM_CarAxleRollSweep21(benchmark::State& state) {
  const Design& d = car().front;
  const Corner<double> c = makeCorner(d.hardpoints, d.layout);
  for (auto _ : state) {
    Sweep s = sweepOf(Motion::Roll, c, d);
    benchmark::DoNotOptimize(s.positions.data());
  }
}
BENCHMARK(BM_CarAxleRollSweep21)->Unit(benchmark::kMicrosecond);

// The vehicle values from the two axles' ride-height contributions (their analyses done).
void BM_VehicleValues(benchmark::State& state) {
  const VehicleDesign& v = car();
  const Analysis front = analyze(v.front), rear = analyze(v.rear);
  for (auto _ : state) {
    AxleRide<double> f, r;
    axleRide(v.front, front, f);
    axleRide(v.rear, rear, r);
    VehicleValues<double> values = vehicleValues(contribution(f, v.front), contribution(r, v.rear), v.vehicle, v.units);
    benchmark::DoNotOptimize(values.values.data());
  }
}
BENCHMARK(BM_VehicleValues)->Unit(benchmark::kMicrosecond);

void BM_RideHeightGains(benchmark::State& state) {
  const Design& d = baseline();
  const Corner<double> c = makeCorner(d.hardpoints, d.layout);
  const MotionParams params = motionParams(d);
  const double angle = 0.0;
  for (auto _ : state) {
    Metrics<double> g = rideGains(Motion::Heave, c, params, &angle);
    benchmark::DoNotOptimize(g.values.data());
  }
}
BENCHMARK(BM_RideHeightGains)->Unit(benchmark::kMicrosecond);

// One exact pose at a given lower-arm angle (no travel inversion).
void BM_PoseAtAngle(benchmark::State& state) {
  const Corner<double> c = makeCorner(baseline().hardpoints);
  Pose<double> p;
  double angle = 0.01;
  for (auto _ : state) {
    benchmark::DoNotOptimize(poseAtAngle(c, angle, p));
    benchmark::DoNotOptimize(p.contact.y);
  }
}
BENCHMARK(BM_PoseAtAngle)->Unit(benchmark::kNanosecond);

// One position at an exact travel (Newton from the neighbouring position's solution).
void BM_SolveTravel(benchmark::State& state) {
  const Corner<double> c = makeCorner(baseline().hardpoints);
  const TravelSolver solver(c);
  const TravelSolution near = solver.solve(1.0, solver.rideHeight(), 0.0);
  Pose<double> pose;
  for (auto _ : state) {
    const TravelSolution s = solver.solve(1.08, near, near.angle + 0.08 / near.slope, &pose);
    benchmark::DoNotOptimize(s.angle);
  }
}
BENCHMARK(BM_SolveTravel)->Unit(benchmark::kNanosecond);

// Every corner metric at one solved pose (velocity analysis included).
void BM_MetricsAtPose(benchmark::State& state) {
  const Corner<double> c = makeCorner(baseline().hardpoints);
  Pose<double> p;
  poseAtAngle(c, 0.01, p);
  for (auto _ : state) {
    Metrics<double> m = cornerMetrics(c, baseline().vehicle, p);
    benchmark::DoNotOptimize(m.values.data());
  }
}
BENCHMARK(BM_MetricsAtPose)->Unit(benchmark::kNanosecond);

Problem problemFor(const std::string& targets) {
  return io::readProblem(baseline(), std::string(SLASIM_SOURCE_DIR) + "/targets/" + targets);
}

const Problem& fsaeProblem() {
  static const Problem p = problemFor("fsae_improved.json");
  return p;
}

// One objective evaluation of the optimizer: the five targets of targets/fsae_improved.json
// (a full sweep, the exact camber gain, the toe curve) at the start design.
void BM_ObjectiveEvaluation(benchmark::State& state) {
  const Problem& p = fsaeProblem();
  const std::vector<double> x = p.start();
  TargetValues<double> v;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluateTargets(p, x.data(), v));
    benchmark::DoNotOptimize(v.statistics.data());
  }
}
BENCHMARK(BM_ObjectiveEvaluation)->Unit(benchmark::kMicrosecond);

// The same with exact derivatives with respect to all 11 variables (Jet<double, 11>): the
// Jacobian of every target value and every per-position toe value.
void BM_ObjectiveJacobian(benchmark::State& state) {
  const Problem& p = fsaeProblem();
  const std::vector<double> x = p.start();
  using J = ceres::Jet<double, 11>;
  std::vector<J> xj(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) xj[i] = J(x[i], static_cast<int>(i));
  TargetValues<J> v;
  for (auto _ : state) {
    benchmark::DoNotOptimize(evaluateTargets(p, xj.data(), v));
    benchmark::DoNotOptimize(v.statistics.data());
  }
}
BENCHMARK(BM_ObjectiveJacobian)->Unit(benchmark::kMicrosecond);

// The whole `slasim optimize examples/fsae_baseline.json targets/fsae_improved.json` search.
void BM_OptimizeFsaeImproved(benchmark::State& state) {
  const Problem& p = fsaeProblem();
  for (auto _ : state) {
    OptimizeResult r = optimize(p, {});
    benchmark::DoNotOptimize(r.x.data());
  }
}
BENCHMARK(BM_OptimizeFsaeImproved)->Unit(benchmark::kMillisecond)->Iterations(5);

// The optimizer's extensions on the seed's targets, each a whole search as `slasim optimize`
// runs it: with packaging constraints (targets/fsae_packaging.json), with the bump-steer target
// robust to +-0.01 in (targets/fsae_robust.json, its Monte Carlo check included), and a
// 10-point trade-off front (targets/fsae_tradeoff.json, camber gain against roll camber).
void BM_OptimizeTargets(benchmark::State& state, const char* targets) {
  const Problem p = problemFor(targets);
  for (auto _ : state) {
    OptimizeResult r = optimize(p, {});
    benchmark::DoNotOptimize(r.x.data());
  }
}
BENCHMARK_CAPTURE(BM_OptimizeTargets, Packaging, "fsae_packaging.json")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_OptimizeTargets, RobustBumpSteer, "fsae_robust.json")->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_ParetoFront10(benchmark::State& state) {
  const Problem p = problemFor("fsae_tradeoff.json");
  for (auto _ : state) {
    ParetoFront f = paretoFront(p, 1, 5, 10, {});  // camber.gain, roll.camber_ground_left.gain
    benchmark::DoNotOptimize(f.points.data());
  }
}
BENCHMARK(BM_ParetoFront10)->Unit(benchmark::kMillisecond)->Iterations(2);

// The exact Jacobian of all default statistics (10 for the baseline) with respect to all 30
// hard-point coordinates, as `slasim sensitivity` computes it.
void BM_SensitivityJacobian30(benchmark::State& state) {
  const Design& d = baseline();
  const std::vector<StatisticRef> stats = defaultStatistics(d.vehicle);
  for (auto _ : state) {
    std::optional<Sensitivity> s = sensitivity(d, stats);
    benchmark::DoNotOptimize(s->jacobian.data());
  }
}
BENCHMARK(BM_SensitivityJacobian30)->Unit(benchmark::kMicrosecond);

// Monte Carlo tolerance study, 100000 samples of the baseline at 0.001 in, on all cores.
void BM_Tolerance100k(benchmark::State& state) {
  const Design& d = baseline();
  const std::vector<StatisticRef> stats = defaultStatistics(d.vehicle);
  ToleranceSpec spec;
  spec.tolerance.fill(0.001);
  spec.samples = 100000;
  for (auto _ : state) {
    ToleranceResult r = toleranceStudy(d, stats, spec);
    benchmark::DoNotOptimize(r.statistics.data());
  }
}
BENCHMARK(BM_Tolerance100k)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

// The HTML report of the baseline, every plot included, from a finished analysis.
void BM_ReportBaseline(benchmark::State& state) {
  const Design& d = baseline();
  const Analysis a = analyze(d);
  for (auto _ : state) {
    std::string html = report::analysisReport(d, a);
    benchmark::DoNotOptimize(html.data());
  }
}
BENCHMARK(BM_ReportBaseline)->Unit(benchmark::kMicrosecond);

// What `slasim serve` draws for one edit: every plot of the baseline with a reference overlaid,
// rendered to SVG (the analyses done).
void BM_ServePlots(benchmark::State& state) {
  const Design& d = baseline();
  const Analysis a = analyze(d), ref = analyze(d);
  for (auto _ : state) {
    std::size_t bytes = 0;
    for (const report::Plot& p : report::designPlots(d, {{"reference", &ref, "#8a8a8a", true}, {"design", &a, "#1f77b4", false}}))
      bytes += report::renderSvg(p).size();
    benchmark::DoNotOptimize(bytes);
  }
}
BENCHMARK(BM_ServePlots)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

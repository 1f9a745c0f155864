#include "slasim/analysis.hpp"

#include "slasim/gains.hpp"

namespace slasim {

const MotionResult* Analysis::motion(Motion m) const {
  switch (m) {
    case Motion::Heave: return &heave;
    case Motion::Steer: return steer ? &*steer : nullptr;
    case Motion::Roll: break;
  }
  return roll ? &*roll : nullptr;
}

std::optional<double> Analysis::statistic(Motion motion_kind, Metric m, Statistic s, const std::optional<Window>& window) const {
  const MotionResult* r = motion(motion_kind);
  if (!r) return std::nullopt;
  return r->statistic(m, s, window);
}

MotionParams motionParams(const Design& design, double rack) {
  MotionParams p;
  p.vehicle = design.vehicle;
  p.rack = modelRack(design, rack);
  return p;
}

double modelRack(const Design& design, double rack) { return design.side == Side::Right ? -rack : rack; }

namespace {

Metrics<double> gainsOf(const Corner<double>& corner, const Sweep& sweep) {
  if (sweep.positions.empty()) return {};
  const SweepPosition& ride = sweep.ride();
  return rideGains(sweep.motion, corner, sweep.params, ride.x.data());
}

}  // namespace

std::vector<double> motionValues(Motion motion, const Design& d) {
  switch (motion) {
    case Motion::Heave: return sweepValues(0.5 * d.analysis.travel, d.analysis.steps);
    case Motion::Steer:
      if (!d.steering) return {};
      return sweepValues(0.5 * d.steering->rack_travel, d.steering->steps);
    case Motion::Roll: break;
  }
  return sweepValues(d.analysis.roll, d.analysis.roll_steps);
}

Sweep sweepOf(Motion motion, const Corner<double>& corner, const Design& d, double rack) {
  switch (motion) {
    case Motion::Heave: return runHeaveSweep(corner, motionParams(d, rack), d.analysis.travel, d.analysis.steps);
    case Motion::Steer: {
      if (!d.steering) break;
      const SteeringSettings& s = *d.steering;
      return runSteerSweep(corner, motionParams(d), s.rack_travel, s.steps, s.c_factor, d.side == Side::Right);
    }
    case Motion::Roll: return runRollSweep(corner, motionParams(d), d.analysis.roll, d.analysis.roll_steps);
  }
  Sweep none;  // the design does not have this motion
  none.motion = motion;
  return none;
}

std::vector<SummaryItem> summaryItems(const Design& d, const Analysis& a) {
  std::vector<SummaryItem> items;
  const Units u = d.units;
  for (int i = 0; i < kMetricCount; ++i) {
    const Metric m = static_cast<Metric>(i);
    if (!applies(m, Motion::Heave, d)) continue;
    items.push_back({std::string(info(m).name) + "_gain", std::string(info(m).label) + " gain",
                     statisticUnit(m, Statistic::Gain, Motion::Heave, u), a.statistic(m, Statistic::Gain)});
  }
  items.push_back({"toe_max_abs_change", "largest toe change over the travel", "deg", a.statistic(Metric::Toe, Statistic::MaxAbsChange)});
  items.push_back({"camber_max_abs_change", "largest camber change over the travel", "deg",
                   a.statistic(Metric::Camber, Statistic::MaxAbsChange)});
  if (a.roll) {
    auto roll = [&](const char* key, const char* label, Metric m) {
      items.push_back({key, label, statisticUnit(m, Statistic::Gain, Motion::Roll, u), a.roll->statistic(m, Statistic::Gain)});
    };
    roll("roll_camber", "roll camber (camber to the ground per degree of roll)", Metric::CamberGroundLeft);
    roll("roll_steer", "roll steer (left toe per degree of roll)", Metric::ToeLeft);
    roll("roll_center_migration", "roll-centre lateral migration", Metric::RollCenterLateral);
    const ActuationLayout& al = d.layout.actuation;
    const std::string stiffness = unitName(Quantity::RollStiffness, u);
    if (al.has() && al.rate) {
      const std::optional<double> rate = a.statistic(Metric::WheelRate, Statistic::Static);
      const std::optional<double> travel = a.roll->statistic(Metric::TravelLeft, Statistic::Gain);
      std::optional<double> k;
      // Both wheels' springs: moment = 2 wheel_rate (dtravel/dphi)^2 phi, phi in radians per degree.
      if (rate && travel) k = 2.0 * *rate * *travel * *travel * kDegreesPerRadian;
      items.push_back({"roll_stiffness_springs", "roll stiffness of the springs", stiffness, k, Quantity::RollStiffness});
    }
    if (al.bar && al.bar_rate) {
      const std::optional<double> twist = a.roll->statistic(Metric::BarTwist, Statistic::Gain);
      std::optional<double> k;
      if (twist) k = *al.bar_rate * *twist * *twist;
      items.push_back({"roll_stiffness_bar", "roll stiffness of the anti-roll bar", stiffness, k, Quantity::RollStiffness});
    }
  }
  if (a.steer && !a.steer->sweep.positions.empty()) {
    const SweepPosition& end = a.steer->sweep.positions.back();
    items.push_back({"ackermann_full_lock", "Ackermann at full lock", "%",
                     end.metrics.has(Metric::Ackermann) ? std::optional<double>(end.metrics[Metric::Ackermann]) : std::nullopt});
    if (d.steering->c_factor)
      items.push_back({"steering_ratio", "steering ratio at the centre", "deg/deg",
                       a.steer->statistic(Metric::SteeringRatio, Statistic::Static)});
  }
  return items;
}

Analysis analyze(const Design& design, const AnalyzeOptions& options) {
  Analysis a;
  a.corner = makeCorner(design.hardpoints, design.layout);
  auto run = [&](Motion m) {
    MotionResult r;
    r.sweep = sweepOf(m, a.corner, design, m == Motion::Heave ? options.rack : 0.0);
    r.gains = gainsOf(a.corner, r.sweep);
    return r;
  };
  a.heave = run(Motion::Heave);
  a.cornering = corneringRollCenters(a.corner, a.heave.sweep);
  if ((options.motions & kSteer) && hasMotion(Motion::Steer, design)) a.steer = run(Motion::Steer);
  if (options.motions & kRoll) a.roll = run(Motion::Roll);
  return a;
}

}  // namespace slasim

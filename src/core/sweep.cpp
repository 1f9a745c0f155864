#include "slasim/sweep.hpp"

#include <algorithm>
#include <cmath>

namespace slasim {

std::vector<double> sweepValues(double half_range, int steps) {
  std::vector<double> values;
  values.reserve(2 * steps + 1);
  for (int k = -steps; k <= steps; ++k) values.push_back(half_range * k / steps);
  return values;
}

namespace {

// Where a motion binds, between a solved state `good` and the value `bad` at which it could not
// be solved: bisection, each midpoint solved from the last state that was (so that the rack and
// roll solves start near their answer). `solveAt(from, value, out)` solves the motion at `value`
// from the solved state `from` into `out` and says whether it could (a failure's reason is the
// caller's to keep); `valueOf(state)` is the motion's value at a solved state; the search stops
// once `near(good's value, bad)` or after `iterations` halvings. Returns the last solved state.
// (The one bisection of every motion: the rack, the roll and the spring's over-centre angle.)
template <typename State, typename ValueOf, typename SolveAt, typename Near>
State locateBinding(State good, double bad, int iterations, ValueOf valueOf, SolveAt solveAt, Near near) {
  for (int i = 0; i < iterations && !near(valueOf(good), bad); ++i) {
    const double mid = 0.5 * (valueOf(good) + bad);
    State m;
    if (solveAt(good, mid, m)) good = std::move(m);
    else bad = mid;
  }
  return good;
}

// ---- Heave ------------------------------------------------------------------------------

// Fills a heave position in place (positions are large: no copies).
void fillHeave(SweepPosition& p, const HeaveSystem<double>& system, double travel, const TravelSolution& s,
               const PoseRates<double>& rates) {
  p.at = travel;
  p.x[0] = s.angle;
  p.jacobian[0] = s.slope;
  cornerMetricsInto(system.corner, system.params.vehicle, p.state.left, rates, p.metrics);
}

// Where the spring's motion ratio passes through zero between two solved angles (its sign at
// `good` is `sign`): the spring goes over centre there. Returns that angle's travel.
double overCentreTravel(const Corner<double>& c, double rack, double good, double bad, double sign) {
  Pose<double> pose;
  const double angle = locateBinding(
      good, bad, 100, [](double a) { return a; },
      [&](double, double mid, double& out) {
        out = mid;
        return poseAt(c, Inputs<double>{mid, rack}, pose) == Assembly::Ok && armRates(c, pose).spring_rate * sign > 0.0;
      },
      [](double g, double b) { return std::abs(b - g) <= kSameAngle * (1.0 + std::abs(g)); });
  poseAt(c, Inputs<double>{angle, rack}, pose);
  return pose.travel;
}

// Solves one direction (sign +1 jounce, -1 rebound) outward from ride height, appending each
// position to `out` in the order solved. Returns the limit where the direction binds, if any.
// Position k of the direction goes to slot(k) of `out` (sized 2 steps + 1, ride in the middle);
// returns the number of positions solved and the limit where the direction binds, if any.
std::optional<SweepLimit> heaveDirection(const TravelSolver& solver, const HeaveSystem<double>& system,
                                         const TravelSolution& ride, double half_travel, int steps, int sign,
                                         std::vector<SweepPosition>& out, int& solved, double spring_sign) {
  TravelSolution previous = ride, before = ride;
  solved = 0;
  PoseRates<double> rates;
  for (int k = 1; k <= steps; ++k) {
    const double target = sign * half_travel * k / steps;
    // Predict the angle from the inverse function angle(travel): its slope at the previous
    // position, and its curvature from the change of that slope since the one before.
    const double dh = target - previous.travel;
    double curvature = 0.0;
    if (k >= 2) curvature = (1.0 / previous.slope - 1.0 / before.slope) / (previous.travel - before.travel);
    // Near a binding the slope grows fast and the quadratic prediction can overshoot to the
    // other sign; the solver takes the way the angle must move from that slope's sign, so a
    // prediction that disagrees with the exact slope here is dropped for the linear one.
    const double predicted = 1.0 / (1.0 / previous.slope + curvature * dh);
    const bool trusted = std::isfinite(predicted) && predicted * previous.slope > 0.0 &&
                         std::abs(predicted) < 4.0 * std::abs(previous.slope) && 4.0 * std::abs(predicted) > std::abs(previous.slope);
    if (!trusted) curvature = 0.0;
    const double guess = previous.angle + dh / previous.slope + 0.5 * curvature * dh * dh;
    TravelSolution from = previous;
    from.slope = trusted ? predicted : previous.slope;  // predicted slope near the target
    SweepPosition& p = out[steps + sign * k];
    const TravelSolution s = solver.solve(target, from, guess, &p.state.left, &rates);
    if (s.reach != Reach::Ok) return SweepLimit{sign * half_travel, s.travel, s.reach, false};
    if (spring_sign != 0.0 && !(rates.spring_rate * spring_sign > 0.0)) {
      const double at = overCentreTravel(system.corner, solver.rack(), previous.angle, s.angle, spring_sign);
      return SweepLimit{sign * half_travel, at, Reach::SpringOverCentre, false};
    }
    fillHeave(p, system, target, s, rates);
    ++solved;
    before = previous;
    previous = s;
  }
  return std::nullopt;
}

// ---- Steer ------------------------------------------------------------------------------

// The left corner solved at zero travel with the rack at `rack`.
struct RackSolution {
  double rack = 0.0;
  double angle = 0.0;
  double slope = 0.0;           // d travel / d angle
  double angle_per_rack = 0.0;  // d angle / d rack with the travel held
  double toe_rate = 0.0;        // d toe / d rack with the travel held
  Pose<double> pose;
  PoseRates<double> rates;      // for a unit lower-arm angle
};

// Solves rack `rack` from the angle `guess`, where d travel / d angle is expected to be
// `slope` (0: unknown, take the exact one there); reach says why when it cannot.
Reach solveAtRack(const Corner<double>& c, double rack, double guess, double slope, RackSolution& out) {
  const TravelSolver solver(c, rack);
  // From the guess, the solver's first step uses the predicted slope and its next evaluation
  // (at the solution, typically) the exact one.
  TravelSolution from{Reach::Ok, guess, slope, 0.0};
  Pose<double> at_guess;
  const Assembly a = poseAt(c, Inputs<double>{guess, rack}, at_guess);
  if (a != Assembly::Ok) return reachOf(a);
  from.travel = at_guess.travel;
  if (slope == 0.0) from.slope = travelSlope(c, at_guess);
  const TravelSolution s = solver.solve(0.0, from, guess - from.travel / from.slope, &out.pose, &out.rates);
  if (s.reach != Reach::Ok) return s.reach;
  out.rack = rack;
  out.angle = s.angle;
  out.slope = s.slope;
  const RackRate<double> r = rackRate(c, out.pose, out.rates, s.slope);
  out.angle_per_rack = r.angle;
  out.toe_rate = r.toe;
  return Reach::Ok;
}

// One direction of the rack from the centre; returns the limit where it binds.
std::optional<SweepLimit> rackDirection(const Corner<double>& c, const RackSolution& centre, double half, int steps, int sign,
                                        std::vector<RackSolution>& out) {
  out.reserve(out.size() + steps);  // `last` points into `out`: it must not reallocate
  const RackSolution* last = &centre;
  const RackSolution* before = nullptr;
  for (int k = 1; k <= steps; ++k) {
    const double rack = sign * half * k / steps;
    // The angle along the rack: its slope at the last position, its curvature from the one before.
    auto guessAt = [&](double r) {
      const double dr = r - last->rack;
      const double curvature = before ? (last->angle_per_rack - before->angle_per_rack) / (last->rack - before->rack) : 0.0;
      return last->angle + last->angle_per_rack * dr + 0.5 * curvature * dr * dr;
    };
    // The slope d travel / d angle along the rack, extrapolated from the last two positions.
    const double slope = before ? last->slope + (last->slope - before->slope) / (last->rack - before->rack) * (rack - last->rack) : 0.0;
    RackSolution& s = out.emplace_back();
    Reach reach = solveAtRack(c, rack, guessAt(rack), slope, s);
    if (reach != Reach::Ok) {
      out.pop_back();
      // Bisect the rack between the last solved position and this one for where it binds.
      const RackSolution good = locateBinding(
          *last, rack, 60, [](const RackSolution& r) { return r.rack; },
          [&](const RackSolution& from, double mid, RackSolution& m) {
            const Reach r = solveAtRack(c, mid, from.angle + from.angle_per_rack * (mid - from.rack), 0.0, m);
            if (r != Reach::Ok) reach = r;
            return r == Reach::Ok;
          },
          [](double g, double b) { return std::abs(b - g) <= 1e-12 * (1.0 + std::abs(g)); });
      return SweepLimit{sign * half, good.rack, reach, false};
    }
    before = last;
    last = &s;
  }
  return std::nullopt;
}

// ---- Roll -------------------------------------------------------------------------------

// dF/dx of the roll constraints at a state (row-major 2 x 2), from the velocity analysis.
std::array<double, 4> rollJacobian(const Corner<double>& c, const AxleState<double>& s, double degrees) {
  const Vec3<double> n = groundNormal(degrees, false), n_m = groundNormal(degrees, true);
  const PoseRates<double> left = armRates(c, s.left), right = armRates(c, s.right);
  return {travelRate(c, s.left, left), travelRate(c, s.right, right),
          dot(n, contactVelocity(c, s.left, left, n)), -dot(n_m, contactVelocity(c, s.right, right, n_m))};
}

// dF/dphi (per degree) of the roll constraints with the poses held: only the ground turns.
std::array<double, 2> rollRate(const Corner<double>& c, const AxleState<double>& s, double degrees) {
  using J = ceres::Jet<double, 1>;
  auto lift = [](const Vec3<double>& v) { return Vec3<J>{J(v.x), J(v.y), J(v.z)}; };
  const J phi(degrees, 0);
  const Vec3<J> n = groundNormal(phi, false), n_m = groundNormal(phi, true);
  const J radius(c.tyre_radius);
  const Vec3<J> c_left = lowestPoint(lift(s.left.wheel_center), lift(s.left.spin_axis), radius, n);
  const Vec3<J> c_right = mirrored(lowestPoint(lift(s.right.wheel_center), lift(s.right.spin_axis), radius, n_m));
  return {0.0, dot(n, c_left - c_right).v[0]};
}

struct RollAttempt {
  bool ok = false;
  Reach reach = Reach::Ok;  // why not, and on which side
  bool right = false;
};

// Newton on the two roll constraints at `degrees` from `x`; on success x, state, jacobian hold
// the solution.
RollAttempt solveRoll(const RollSystem<double>& system, double degrees, std::array<double, 2>& x, AxleState<double>& state,
                      std::array<double, 4>& jacobian) {
  const Corner<double>& c = system.corner;
  std::array<double, 2> last_good = x;
  bool have_good = false;
  RollAttempt attempt;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const Assembly left = poseAt(c, Inputs<double>{x[0], 0.0}, state.left);
    const Assembly right = left == Assembly::Ok ? poseAt(c, Inputs<double>{x[1], 0.0}, state.right) : Assembly::Ok;
    if (left != Assembly::Ok || right != Assembly::Ok) {
      attempt.reach = reachOf(left != Assembly::Ok ? left : right);
      attempt.right = left == Assembly::Ok;
      if (!have_good) return attempt;
      for (int i = 0; i < 2; ++i) x[i] = 0.5 * (x[i] + last_good[i]);  // step back toward the last assembled point
      continue;
    }
    double f[2];
    system.residuals(state, degrees, f);
    jacobian = rollJacobian(c, state, degrees);
    if (std::abs(f[0]) <= kSolveTolerance && std::abs(f[1]) <= kSolveTolerance) {
      attempt.ok = true;
      return attempt;
    }
    const std::array<double, 2> step = detail::solveSmall<double, double, 2>(jacobian.data(), {f[0], f[1]});
    if (!std::isfinite(step[0]) || !std::isfinite(step[1])) {
      attempt.reach = Reach::TravelReverses;
      return attempt;
    }
    last_good = x;
    have_good = true;
    const double scale = std::min(1.0, kMaxAngleStep / std::max(std::abs(step[0]), std::abs(step[1])));
    for (int i = 0; i < 2; ++i) x[i] -= scale * step[i];
  }
  attempt.reach = Reach::TravelReverses;
  return attempt;
}

// The predicted inputs at `degrees` from a solved position: along the solution's tangent.
std::array<double, 2> rollGuess(const Corner<double>& c, const SweepPosition& from, double degrees) {
  const std::array<double, 2> rate = rollRate(c, from.state, from.at);
  const std::array<double, 2> dx = detail::solveSmall<double, double, 2>(from.jacobian.data(), {-rate[0], -rate[1]});
  const double dphi = degrees - from.at;
  return {from.x[0] + dx[0] * dphi, from.x[1] + dx[1] * dphi};
}

bool rollPosition(const RollSystem<double>& system, const SweepPosition& from, double degrees, SweepPosition& out,
                  RollAttempt& attempt) {
  out.at = degrees;
  out.x = rollGuess(system.corner, from, degrees);
  attempt = solveRoll(system, degrees, out.x, out.state, out.jacobian);
  if (!attempt.ok) return false;
  out.metrics = system.metrics(out.state, degrees);
  return true;
}

std::optional<SweepLimit> rollDirection(const RollSystem<double>& system, const SweepPosition& ride, double roll, int steps,
                                        int sign, std::vector<SweepPosition>& out) {
  out.reserve(out.size() + steps);  // `last` points into `out`: it must not reallocate
  const SweepPosition* last = &ride;
  for (int k = 1; k <= steps; ++k) {
    const double degrees = sign * roll * k / steps;
    SweepPosition p;
    RollAttempt attempt;
    if (!rollPosition(system, *last, degrees, p, attempt)) {
      // Bisect the roll angle for where a corner binds.
      const SweepPosition good = locateBinding(
          *last, degrees, 60, [](const SweepPosition& q) { return q.at; },
          [&](const SweepPosition& from, double mid, SweepPosition& m) {
            RollAttempt a;
            if (rollPosition(system, from, mid, m, a)) return true;
            attempt = a;
            return false;
          },
          [](double g, double b) { return std::abs(b - g) <= 1e-10; });
      return SweepLimit{sign * roll, good.at, attempt.reach, attempt.right};
    }
    out.push_back(p);
    last = &out.back();
  }
  return std::nullopt;
}

}  // namespace

Sweep runHeaveSweep(const Corner<double>& corner, const MotionParams& params, double total_travel, int steps) {
  Sweep sweep;
  sweep.motion = Motion::Heave;
  sweep.params = params;
  const HeaveSystem<double> system{corner, sweep.params};
  const TravelSolver solver(corner, params.rack);
  // Every position is solved in its final slot, outward from ride height in each direction;
  // the slots a binding direction did not reach are dropped at the end.
  std::vector<SweepPosition>& positions = sweep.positions;
  positions.resize(2 * static_cast<std::size_t>(steps) + 1);
  SweepPosition& ride = positions[steps];
  const TravelSolution ride_solution = solver.rideHeight(&ride.state.left);
  if (ride_solution.reach != Reach::Ok) {
    positions.clear();
    sweep.high_limit = SweepLimit{0.0, 0.0, ride_solution.reach, false};
    return sweep;
  }
  const PoseRates<double> ride_rates = armRates(corner, ride.state.left);
  fillHeave(ride, system, 0.0, ride_solution, ride_rates);
  // The spring must keep moving one way: its rate's sign at ride height holds over the travel.
  const double spring_sign = !corner.actuation ? 0.0 : ride_rates.spring_rate < 0.0 ? -1.0 : 1.0;
  const double half = 0.5 * total_travel;
  int rebound = 0, jounce = 0;
  sweep.low_limit = heaveDirection(solver, system, ride_solution, half, steps, -1, positions, rebound, spring_sign);
  sweep.high_limit = heaveDirection(solver, system, ride_solution, half, steps, +1, positions, jounce, spring_sign);
  positions.erase(positions.begin() + steps + jounce + 1, positions.end());
  positions.erase(positions.begin(), positions.begin() + (steps - rebound));
  sweep.ride_index = static_cast<std::size_t>(rebound);
  return sweep;
}

Sweep runSteerSweep(const Corner<double>& corner, MotionParams params, double rack_travel, int steps,
                    std::optional<double> c_factor, bool report_right) {
  Sweep sweep;
  sweep.motion = Motion::Steer;
  RackSolution centre;
  if (solveAtRack(corner, 0.0, 0.0, 0.0, centre) != Reach::Ok) {
    sweep.high_limit = SweepLimit{0.0, 0.0, Reach::TravelReverses, false};
    return sweep;
  }
  const double half = 0.5 * rack_travel;
  std::vector<RackSolution> left_side, right_side;
  const std::optional<SweepLimit> low = rackDirection(corner, centre, half, steps, -1, left_side);
  const std::optional<SweepLimit> high = rackDirection(corner, centre, half, steps, +1, right_side);
  // The right wheel at rack r is the left corner at -r: keep the racks solved both ways.
  const std::size_t reach = std::min(left_side.size(), right_side.size());
  std::vector<const RackSolution*> racks;
  for (std::size_t k = reach; k-- > 0;) racks.push_back(&left_side[k]);
  racks.push_back(&centre);
  for (std::size_t k = 0; k < reach; ++k) racks.push_back(&right_side[k]);
  sweep.low_limit = low;
  sweep.high_limit = high;
  if (!low && left_side.size() > reach) sweep.low_limit = SweepLimit{-half, -high->reached, high->reach, true};
  if (!high && right_side.size() > reach) sweep.high_limit = SweepLimit{half, -low->reached, low->reach, true};

  SteerGeometry& g = params.steer;
  g.wheelbase = params.vehicle.wheelbase;
  g.c_factor = c_factor;
  g.report_right = report_right;
  g.wheel_sign = -centre.toe_rate >= 0.0 ? 1.0 : -1.0;  // d mean steer / d rack at the centre
  sweep.params = params;

  const std::size_t n = racks.size();
  sweep.ride_index = reach;
  sweep.positions.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const RackSolution& left = *racks[k];
    const RackSolution& right = *racks[n - 1 - k];
    SweepPosition& p = sweep.positions[k];
    p.at = left.rack;
    p.x = {left.angle, right.angle};
    p.jacobian = {left.slope, 0.0, 0.0, right.slope};
    p.state.left = left.pose;
    p.state.right = right.pose;
    const SteerRates<double> rates{left.rates, right.rates, left.toe_rate, right.toe_rate};
    steerMetricsInto(corner, params.vehicle, sweep.params.steer, p.state.left, p.state.right, left.rack, rates, p.metrics);
  }
  return sweep;
}

Sweep runRollSweep(const Corner<double>& corner, const MotionParams& params, double roll, int steps) {
  Sweep sweep;
  sweep.motion = Motion::Roll;
  sweep.params = params;
  const RollSystem<double> system{corner, sweep.params};
  SweepPosition ride;
  const RollAttempt attempt = solveRoll(system, 0.0, ride.x, ride.state, ride.jacobian);
  if (!attempt.ok) {
    sweep.high_limit = SweepLimit{0.0, 0.0, attempt.reach, attempt.right};
    return sweep;
  }
  ride.metrics = system.metrics(ride.state, 0.0);
  std::vector<SweepPosition>& positions = sweep.positions;
  positions.reserve(2 * static_cast<std::size_t>(steps) + 1);
  sweep.low_limit = rollDirection(system, ride, roll, steps, -1, positions);
  std::reverse(positions.begin(), positions.end());
  sweep.ride_index = positions.size();
  positions.push_back(ride);
  sweep.high_limit = rollDirection(system, ride, roll, steps, +1, positions);
  return sweep;
}

std::vector<CorneringRollCenter> corneringRollCenters(const Corner<double>& corner, const Sweep& sweep) {
  std::vector<CorneringRollCenter> out;
  if (sweep.positions.empty()) return out;
  const std::size_t ride = sweep.ride_index;
  const std::size_t reach = std::min(ride, sweep.positions.size() - 1 - ride);
  const double half_track = corner.ride_contact.x;
  for (std::size_t k = 0; k <= reach; ++k) {
    const SweepPosition& left = sweep.positions[ride + k];   // jounce h on the left corner
    const SweepPosition& right = sweep.positions[ride - k];  // rebound h, mirrored to the right
    const Vec3<double>& cl = left.pose().contact;
    const Vec3<double>& cr = right.pose().contact;
    const Homogeneous2<double> line_left = join(point2(cl.x, cl.y), left.metrics.fvic);
    const Homogeneous2<double> line_right = join(point2(-cr.x, cr.y), mirroredX(right.metrics.fvic));
    const Homogeneous2<double> centre = join(line_left, line_right);
    CorneringRollCenter rc;
    rc.travel = left.at;
    rc.roll_angle = std::atan(left.at / half_track) * kDegreesPerRadian;
    rc.defined = !isFarOrInfinite(centre, kFarAway);
    if (rc.defined) {
      rc.lateral = centre.x / centre.w;
      rc.height = centre.y / centre.w - corner.ride_contact.y;
    }
    out.push_back(rc);
  }
  return out;
}

}  // namespace slasim

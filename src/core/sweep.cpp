#include "slasim/sweep.hpp"

#include <ceres/jet.h>

#include "slasim/analysis.hpp"
#include "slasim/bisection.hpp"
#include "slasim/jet.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

namespace slasim {

std::vector<double> sweepValues(double half_range, int steps) {
  std::vector<double> values;
  values.reserve(2 * steps + 1);
  for (int k = -steps; k <= steps; ++k) values.push_back(half_range * k / steps);
  return values;
}

namespace {

// A solved position as the continuation sees it: the motion variable, the inputs, and the
// exact tangent d inputs / d variable there (from the motion's constraint Jacobian).
template <std::size_t N>
struct Knot {
  double at = 0.0;
  std::array<double, N> x{};
  std::array<double, N> tangent{};
};

// The predicted inputs at `at` from the last solved knot: along its exact tangent, with the
// tangent's change since the knot before (when there is one) as the curvature. Near a binding
// the tangent grows fast and the quadratic term can overshoot; a predicted tangent that
// disagrees with the last one in sign or by more than a factor of 4 drops the curvature.
// `tangent_at` receives the tangent predicted at `at` (the last one when the curvature is dropped).
template <std::size_t N>
std::array<double, N> predictInputs(const Knot<N>& last, const Knot<N>* before, double at, std::array<double, N>& tangent_at) {
  const double d = at - last.at;
  std::array<double, N> curvature{};
  bool trusted = before != nullptr;
  for (std::size_t i = 0; i < N && trusted; ++i) {
    curvature[i] = (last.tangent[i] - before->tangent[i]) / (last.at - before->at);
    const double predicted = last.tangent[i] + curvature[i] * d;
    trusted = std::isfinite(predicted) && predicted * last.tangent[i] > 0.0 && std::abs(predicted) < 4.0 * std::abs(last.tangent[i]) &&
              4.0 * std::abs(predicted) > std::abs(last.tangent[i]);
    tangent_at[i] = predicted;
  }
  std::array<double, N> x;
  for (std::size_t i = 0; i < N; ++i) {
    if (!trusted) {
      curvature[i] = 0.0;
      tangent_at[i] = last.tangent[i];
    }
    x[i] = last.x[i] + last.tangent[i] * d + 0.5 * curvature[i] * d * d;
  }
  return x;
}

// ... along the tangent alone (a linear prediction).
template <std::size_t N>
std::array<double, N> predictInputs(const Knot<N>& last, double at) {
  std::array<double, N> tangent;
  return predictInputs(last, static_cast<const Knot<N>*>(nullptr), at, tangent);
}

// The one continuation of every motion: outward from the solved ride position in one
// direction (sign), `steps` equal steps to sign * half. `advance(k, at)` solves position k at
// the motion variable `at` from the knots before it (predictInputs, then the motion's own
// correction) and says whether it could; on the first that cannot, `bind(at)` locates where the
// motion binds (once, with locateBinding) and gives the limit. `solved` counts the positions.
template <typename Advance, typename Bind>
std::optional<SweepLimit> continueMotion(double half, int steps, int sign, int& solved, Advance advance, Bind bind) {
  solved = 0;
  for (int k = 1; k <= steps; ++k) {
    const double at = sign * half * k / steps;
    if (!advance(k, at)) return bind(at);
    ++solved;
  }
  return std::nullopt;
}

// ---- Heave ------------------------------------------------------------------------------

// Fills a heave position in place (positions are large: no copies). For a strut it returns the
// exact d2 travel / d angle2 there (the wheel rate's, else worked out here); 0 otherwise.
double fillHeave(SweepPosition& p, const HeaveSystem<double>& system, double travel, const TravelSolution& s,
                 const PoseRates<double>& rates) {
  p.at = travel;
  p.x[0] = s.angle;
  p.jacobian[0] = s.slope;
  const Corner<double>& c = system.corner;
  if (!std::holds_alternative<MacPherson<double>>(c.linkage)) {
    cornerMetricsInto(c, system.params.vehicle, p.state.left, rates, p.metrics);
    return 0.0;
  }
  // cornerMetricsInto(pose, rates) spelled out, to keep the travel's second derivative.
  const Pose<double>& pose = p.state.left;
  const MetricSet wanted{};
  const InstantAxis<double> axis = needsInstantAxis(wanted) ? instantAxisOf(c, pose) : InstantAxis<double>{};
  // The solver's exact slope is travelRate(c, pose, rates), to the bit (0 where not finite).
  const KnuckleRates<double> k = knuckleRates(c, pose, rates, wanted, std::isfinite(s.slope) && s.slope != 0.0 ? &s.slope : nullptr);
  cornerMetricsInto(c, system.params.vehicle, static_cast<const KnuckleState<double>&>(pose), axis, k, p.metrics, wanted);
  return k.second_order ? k.travel_acceleration : armAccelerations(c, pose, rates).travel_acceleration;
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

// The heave knot of a travel solution: the angle, and its tangent d angle / d travel.
Knot<1> heaveKnot(const TravelSolution& s) { return {s.travel, {s.angle}, {1.0 / s.slope}}; }

// A strut's heave knot also carries the exact d2 angle / d travel2 = -h'' / h'^3 (h the travel
// as a function of the angle).
struct StrutKnot {
  Knot<1> knot;
  double curvature = 0.0;
};

StrutKnot strutKnot(const TravelSolution& s, double travel_acceleration) {
  return {heaveKnot(s), -travel_acceleration / (s.slope * s.slope * s.slope)};
}

// A strut's last knots along the continuation, newest first (up to four), each one step of
// travel from the next. A direction starts from ride height's; the jounce direction has the
// rebound's first three behind it (the travel is one smooth function of the angle through ride
// height), so that its first position already has four.
struct StrutKnots {
  std::array<StrutKnot, 4> k;
  int count = 0;

  void push(const StrutKnot& newest) {
    k[3] = k[2];
    k[2] = k[1];
    k[1] = k[0];
    k[0] = newest;
    count = std::min(count + 1, 4);
  }
};

// The angle one step (`step`, signed) beyond the newest of three or four knots, a step apart:
// the newest knot's angle plus the integral over the step of the polynomial through the knots'
// tangents and curvatures (Hermite interpolation of d angle / d travel). The weights are that
// integral's, worked out once in exact fractions for knots at 0, -1, -2 (-3) steps. The knots'
// own angles enter only through the newest one: an extrapolation through the angles multiplies
// their travels' rounding (some 1e-13 mm) by 60 or more, through the derivatives (exact from the
// velocity analysis to 1e-15 of themselves) only by their weights' sums, 8-9 for three knots and
// 32-34 for four. The newest knot's angle is moved to its node along its tangent first: the
// solver left its travel up to 1e-11 off it.
// In examples/macpherson_front.json's 51-position sweeps (101.6 and 160 mm, steps of 2 and 3.2
// mm) the four knots' lands at most 2e-13 mm from the target, within the travel solver's
// tolerance (1e-11) with a wide margin: the solver's trial at it is the solution, one solve a
// position (47 of the 50, all but the rebound's first two, with fewer knots). The three knots'
// (the rebound's third position only) lands 3e-12 mm off there, but up to 5e-11 mm farther out
// at 3.2 mm steps: the fourth knot's derivatives make the error 15 times smaller.
double hermiteStrutAngle(const StrutKnots& knots, double step, double at) {
  const std::array<StrutKnot, 4>& k = knots.k;
  const double base = k[0].knot.x[0] + k[0].knot.tangent[0] * (at - step - k[0].knot.at);
  const double step_sq = step * step;
  if (knots.count == 3)
    return base + step * (-949.0 / 240 * k[0].knot.tangent[0] + 38.0 / 15 * k[1].knot.tangent[0] + 581.0 / 240 * k[2].knot.tangent[0]) +
           step_sq * (637.0 / 240 * k[0].curvature + 4.5 * k[1].curvature + 173.0 / 240 * k[2].curvature);
  return base +
         step * (-169325.0 / 18144 * k[0].knot.tangent[0] - 4825.0 / 672 * k[1].knot.tangent[0] + 9511.0 / 672 * k[2].knot.tangent[0] +
                 60947.0 / 18144 * k[3].knot.tangent[0]) +
         step_sq * (126467.0 / 30240 * k[0].curvature + 54541.0 / 3360 * k[1].curvature + 35059.0 / 3360 * k[2].curvature +
                    25853.0 / 30240 * k[3].curvature);
}

// The strut's predicted angle at `at` (one step `step` beyond the newest knot): a Taylor series
// from the newest knot with its exact tangent and curvature, and (from the knot before) the
// curvature's change as the third derivative; with three knots or more the Hermite prediction
// (hermiteStrutAngle) instead, unless the two disagree by more than a thousandth of the step's
// change (near a binding; they agree to a millionth of it). The Taylor series alone lands 1e-8 to
// 2e-6 mm from the target in examples/macpherson_front.json's sweeps, where predictInputs' (from
// the tangents alone) lands 1.5e-4 mm off. The tangent predicted at `at` (the Taylor series') goes
// to `tangent_at`: the slope for a Newton step should the trial miss. The double wishbone keeps
// predictInputs: its outputs are promised unchanged to the last digit. A predicted tangent that
// disagrees with the last one in sign or by more than a factor of 4 (near a binding) falls back
// to predictInputs.
double predictStrutAngle(const StrutKnots& knots, double step, double at, double& tangent_at) {
  const StrutKnot& last = knots.k[0];
  const StrutKnot* before = knots.count >= 2 ? &knots.k[1] : nullptr;
  const double d = at - last.knot.at;
  const double t = last.knot.tangent[0];
  const double third = before ? (last.curvature - before->curvature) / (last.knot.at - before->knot.at) : 0.0;
  const double predicted = t + last.curvature * d + 0.5 * third * d * d;
  if (std::isfinite(predicted) && predicted * t > 0.0 && std::abs(predicted) < 4.0 * std::abs(t) && 4.0 * std::abs(predicted) > std::abs(t)) {
    tangent_at = predicted;
    const double taylor = last.knot.x[0] + d * (t + d * (0.5 * last.curvature + d * third / 6.0));
    if (knots.count < 3) return taylor;
    const double hermite = hermiteStrutAngle(knots, step, at);
    return std::abs(hermite - taylor) <= 1e-3 * std::abs(taylor - last.knot.x[0]) ? hermite : taylor;
  }
  std::array<double, 1> tangent;
  const double x = predictInputs(last.knot, before ? &before->knot : nullptr, at, tangent)[0];
  tangent_at = tangent[0];
  return x;
}

// One direction of heave (sign +1 jounce, -1 rebound) from ride height. Position k goes to
// slot steps + sign k of `out` (sized 2 steps + 1, ride in the middle). The travel solver
// corrects each prediction and, where the linkage binds, finds the binding on the lower-arm
// angle (where it is exact); the spring going over centre is located along the continuation.
// A strut's knots carry their exact curvature; `strut_knots` holds the ones the direction starts
// from (ride height's newest), and `opening`, when given, receives ride height's and the
// direction's first three, newest first for the other direction (ride height, then outward).
std::optional<SweepLimit> heaveDirection(const TravelSolver& solver, const HeaveSystem<double>& system,
                                         const TravelSolution& ride, StrutKnots strut_knots, double half_travel, int steps,
                                         int sign, std::vector<SweepPosition>& out, int& solved, double spring_sign,
                                         StrutKnots* opening = nullptr) {
  const bool strut = std::holds_alternative<MacPherson<double>>(system.corner.linkage);
  Knot<1> previous = heaveKnot(ride), before;
  if (opening) *opening = strut_knots;
  const double step = sign * half_travel / steps;
  TravelSolution last = ride;
  PoseRates<double> rates;
  SweepLimit limit{sign * half_travel, 0.0, Reach::Ok, false};
  auto advance = [&](int k, double target) {
    std::array<double, 1> tangent;
    const double guess = strut ? predictStrutAngle(strut_knots, step, target, tangent[0])
                               : predictInputs(previous, k >= 2 ? &before : static_cast<const Knot<1>*>(nullptr), target, tangent)[0];
    TravelSolution from = last;
    from.slope = 1.0 / tangent[0];  // the slope predicted near the target
    SweepPosition& p = out[steps + sign * k];
    const TravelSolution s = solver.solve(target, from, guess, &p.state.left, &rates);
    if (s.reach != Reach::Ok) {
      limit.reached = s.travel;
      limit.reach = s.reach;
      return false;
    }
    if (spring_sign != 0.0 && !(rates.spring_rate * spring_sign > 0.0)) {
      limit.reached = overCentreTravel(system.corner, solver.rack(), last.angle, s.angle, spring_sign);
      limit.reach = Reach::SpringOverCentre;
      return false;
    }
    const double travel_acceleration = fillHeave(p, system, target, s, rates);
    before = previous;
    previous = heaveKnot(s);
    if (strut) {
      const StrutKnot knot = strutKnot(s, travel_acceleration);
      strut_knots.push(knot);
      if (opening && k <= 3) {  // in the order the other direction meets them
        opening->k[k] = knot;
        opening->count = k + 1;
      }
    }
    last = s;
    return true;
  };
  return continueMotion(half_travel, steps, sign, solved, advance, [&](double) { return limit; });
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

Knot<1> rackKnot(const RackSolution& r) { return {r.rack, {r.angle}, {r.angle_per_rack}}; }

// One direction of the rack from the centre (each wheel at zero travel); returns the limit
// where it binds.
std::optional<SweepLimit> rackDirection(const Corner<double>& c, const RackSolution& centre, double half, int steps, int sign,
                                        std::vector<RackSolution>& out) {
  out.reserve(out.size() + steps);  // `last` points into `out`: it must not reallocate
  const RackSolution* last = &centre;
  const RackSolution* before = nullptr;
  Reach reach = Reach::Ok;
  auto advance = [&](int, double rack) {
    const Knot<1> last_knot = rackKnot(*last), before_knot = before ? rackKnot(*before) : Knot<1>{};
    std::array<double, 1> tangent;
    const double guess = predictInputs(last_knot, before ? &before_knot : nullptr, rack, tangent)[0];
    // The slope d travel / d angle along the rack, extrapolated from the last two positions.
    const double slope = before ? last->slope + (last->slope - before->slope) / (last->rack - before->rack) * (rack - last->rack) : 0.0;
    RackSolution& s = out.emplace_back();
    reach = solveAtRack(c, rack, guess, slope, s);
    if (reach != Reach::Ok) {
      out.pop_back();
      return false;
    }
    before = last;
    last = &s;
    return true;
  };
  auto bind = [&](double rack) {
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
  };
  int solved = 0;
  return continueMotion(half, steps, sign, solved, advance, bind);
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
  const Corner<double>& c = *system.axle.left;
  std::array<double, 2> last_good = x;
  bool have_good = false;
  RollAttempt attempt;
  for (int iteration = 0; iteration < 60; ++iteration) {
    const Assembly left = poseAt(c, Inputs<double>{x[0], 0.0}, state.left);
    const Assembly right = left == Assembly::Ok ? poseAt(*system.axle.right, Inputs<double>{x[1], 0.0}, state.right) : Assembly::Ok;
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

// The roll knot of a solved position: d inputs / d roll from the velocity analysis,
// F_x dx/dphi = -F_phi.
Knot<2> rollKnot(const Corner<double>& c, const SweepPosition& p) {
  const std::array<double, 2> rate = rollRate(c, p.state, p.at);
  return {p.at, p.x, detail::solveSmall<double, double, 2>(p.jacobian.data(), {-rate[0], -rate[1]})};
}

bool rollPosition(const RollSystem<double>& system, const std::array<double, 2>& guess, double degrees, SweepPosition& out,
                  RollAttempt& attempt) {
  out.at = degrees;
  out.x = guess;
  attempt = solveRoll(system, degrees, out.x, out.state, out.jacobian);
  if (!attempt.ok) return false;
  out.metrics = system.metrics(out.state, degrees);
  return true;
}

std::optional<SweepLimit> rollDirection(const RollSystem<double>& system, const SweepPosition& ride, double roll, int steps,
                                        int sign, std::vector<SweepPosition>& out) {
  out.reserve(out.size() + steps);  // `last` points into `out`: it must not reallocate
  const Corner<double>& c = *system.axle.left;
  const SweepPosition* last = &ride;
  Knot<2> last_knot = rollKnot(c, ride);
  RollAttempt attempt;
  auto advance = [&](int, double degrees) {
    SweepPosition p;
    if (!rollPosition(system, predictInputs(last_knot, degrees), degrees, p, attempt)) return false;
    out.push_back(p);
    last = &out.back();
    last_knot = rollKnot(c, *last);
    return true;
  };
  auto bind = [&](double degrees) {
    // Bisect the roll angle for where a corner binds.
    const SweepPosition good = locateBinding(
        *last, degrees, 60, [](const SweepPosition& q) { return q.at; },
        [&](const SweepPosition& from, double mid, SweepPosition& m) {
          RollAttempt a;
          if (rollPosition(system, predictInputs(rollKnot(c, from), mid), mid, m, a)) return true;
          attempt = a;
          return false;
        },
        [](double g, double b) { return std::abs(b - g) <= 1e-10; });
    return SweepLimit{sign * roll, good.at, attempt.reach, attempt.right};
  };
  int solved = 0;
  return continueMotion(roll, steps, sign, solved, advance, bind);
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
  const double ride_acceleration = fillHeave(ride, system, 0.0, ride_solution, ride_rates);
  // The spring must keep moving one way: its rate's sign at ride height holds over the travel.
  const double spring_sign = !corner.actuation ? 0.0 : ride_rates.spring_rate < 0.0 ? -1.0 : 1.0;
  const double half = 0.5 * total_travel;
  int rebound = 0, jounce = 0;
  StrutKnots from_ride, through_ride;
  from_ride.push(strutKnot(ride_solution, ride_acceleration));
  sweep.low_limit = heaveDirection(solver, system, ride_solution, from_ride, half, steps, -1, positions, rebound, spring_sign, &through_ride);
  sweep.high_limit = heaveDirection(solver, system, ride_solution, through_ride, half, steps, +1, positions, jounce, spring_sign);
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

// The registry's rows of the motions (metric_info.hpp): each one's range in a design's settings
// and its sweep.
namespace motion_rows {

std::optional<MotionRange> heaveRange(const Design& d) { return MotionRange{0.5 * d.analysis.travel, d.analysis.steps}; }

std::optional<MotionRange> steerRange(const Design& d) {
  if (!d.steering) return std::nullopt;
  return MotionRange{0.5 * d.steering->rack_travel, d.steering->steps};
}

std::optional<MotionRange> rollRange(const Design& d) { return MotionRange{d.analysis.roll, d.analysis.roll_steps}; }

Sweep heaveSweep(const Corner<double>& corner, const Design& d, double rack) {
  return runHeaveSweep(corner, motionParams(d, rack), d.analysis.travel, d.analysis.steps);
}

Sweep steerSweep(const Corner<double>& corner, const Design& d, double) {
  const SteeringSettings& s = *d.steering;
  return runSteerSweep(corner, motionParams(d), s.rack_travel, s.steps, s.c_factor, d.side == Side::Right);
}

Sweep rollSweep(const Corner<double>& corner, const Design& d, double) {
  return runRollSweep(corner, motionParams(d), d.analysis.roll, d.analysis.roll_steps);
}

}  // namespace motion_rows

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

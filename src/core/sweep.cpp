#include "slasim/sweep.hpp"

#include <algorithm>
#include <cmath>

namespace slasim {

std::vector<double> sweepTravels(double total_travel, int steps) {
  std::vector<double> travels;
  travels.reserve(2 * steps + 1);
  const double half = 0.5 * total_travel;
  for (int k = -steps; k <= steps; ++k) travels.push_back(half * k / steps);
  return travels;
}

namespace {

// Solves one direction (sign +1 jounce, -1 rebound) outward from `ride`, appending each
// position to `out` in the order solved. Returns the limit where the direction binds, if any.
std::optional<SweepLimit> sweepDirection(const TravelSolver& solver, const Corner<double>& corner, const Vehicle& vehicle,
                                         const SweepPosition& ride, double half_travel, int steps, int sign,
                                         std::vector<SweepPosition>& out) {
  const std::size_t first = out.size();
  for (int k = 1; k <= steps; ++k) {
    const double target = sign * half_travel * k / steps;
    // Predict the angle from the inverse function angle(travel): its slope at the previous
    // position, and its curvature from the change of that slope since the one before.
    const TravelSolution p = (k == 1 ? ride : out.back()).solution;
    const double dh = target - p.travel;
    double curvature = 0.0;
    if (k >= 2) {
      const TravelSolution& pp = (k == 2 ? ride : out[first + k - 3]).solution;
      curvature = (1.0 / p.slope - 1.0 / pp.slope) / (p.travel - pp.travel);
    }
    TravelSolution from = p;
    from.slope = 1.0 / (1.0 / p.slope + curvature * dh);  // predicted slope near the target
    const double guess = p.angle + dh / p.slope + 0.5 * curvature * dh * dh;
    SweepPosition& current = out.emplace_back();
    const TravelSolution s = solver.solve(target, from, guess, &current.pose);
    if (s.reach != Reach::Ok) {
      out.pop_back();
      return SweepLimit{target, s};
    }
    current.travel = target;
    current.solution = s;
    current.metrics = computeMetrics(corner, vehicle, current.pose);
  }
  return std::nullopt;
}

}  // namespace

Sweep runSweep(const Corner<double>& corner, const Vehicle& vehicle, double total_travel, int steps) {
  const TravelSolver solver(corner);
  Sweep sweep;
  SweepPosition ride;
  ride.travel = 0.0;
  ride.solution = solver.rideHeight();
  poseAtAngle(corner, 0.0, ride.pose);
  ride.metrics = computeMetrics(corner, vehicle, ride.pose);

  // Rebound is solved outward from ride height, then stored reversed ahead of it; jounce is
  // solved straight into place after it.
  const double half = 0.5 * total_travel;
  std::vector<SweepPosition>& positions = sweep.positions;
  positions.reserve(2 * static_cast<std::size_t>(steps) + 1);
  sweep.rebound_limit = sweepDirection(solver, corner, vehicle, ride, half, steps, -1, positions);
  std::reverse(positions.begin(), positions.end());
  sweep.ride_index = positions.size();
  positions.push_back(ride);
  sweep.jounce_limit = sweepDirection(solver, corner, vehicle, ride, half, steps, +1, positions);
  return sweep;
}

std::vector<CorneringRollCenter> corneringRollCenters(const Corner<double>& corner, const Sweep& sweep) {
  std::vector<CorneringRollCenter> out;
  const std::size_t ride = sweep.ride_index;
  const std::size_t reach = std::min(ride, sweep.positions.size() - 1 - ride);
  const double half_track = corner.ride_contact.x;
  for (std::size_t k = 0; k <= reach; ++k) {
    const SweepPosition& left = sweep.positions[ride + k];   // jounce h on the left corner
    const SweepPosition& right = sweep.positions[ride - k];  // rebound h, mirrored to the right
    const Vec3<double>& cl = left.pose.contact;
    const Vec3<double>& cr = right.pose.contact;
    const Homogeneous2<double>& fl = left.metrics.fvic;
    const Homogeneous2<double>& fr = right.metrics.fvic;
    const Homogeneous2<double> line_left = join(point2(cl.x, cl.y), fl);
    const Homogeneous2<double> line_right = join(point2(-cr.x, cr.y), Homogeneous2<double>{-fr.x, fr.y, fr.w});
    const Homogeneous2<double> centre = join(line_left, line_right);
    CorneringRollCenter rc;
    rc.travel = left.travel;
    rc.roll_angle = std::atan(left.travel / half_track) * 180.0 / M_PI;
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

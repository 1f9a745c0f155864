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

// Solves one direction (sign +1 jounce, -1 rebound) outward from ride height.
void sweepDirection(const TravelSolver& solver, const Corner<double>& corner, const Vehicle& vehicle,
                    const SweepPosition& ride, double half_travel, int steps, int sign,
                    std::vector<SweepPosition>& out, std::optional<SweepLimit>& limit) {
  const SweepPosition* previous = &ride;
  SweepPosition current;
  for (int k = 1; k <= steps; ++k) {
    const double target = sign * half_travel * k / steps;
    const double guess = previous->solution.angle + (target - previous->travel) / previous->solution.slope;
    const TravelSolution s = solver.solve(target, previous->solution.angle, guess);
    if (s.reach != Reach::Ok) {
      limit = SweepLimit{target, s};
      return;
    }
    current.travel = target;
    current.solution = s;
    poseAtAngle(corner, s.angle, current.pose);
    current.metrics = computeMetrics(corner, vehicle, current.pose);
    out.push_back(current);
    previous = &out.back();
  }
}

}  // namespace

Sweep runSweep(const Corner<double>& corner, const Vehicle& vehicle, double total_travel, int steps) {
  const TravelSolver solver(corner);
  Sweep sweep;
  SweepPosition ride;
  ride.travel = 0.0;
  ride.solution = solver.solve(0.0, 0.0, 0.0);
  poseAtAngle(corner, ride.solution.angle, ride.pose);
  ride.metrics = computeMetrics(corner, vehicle, ride.pose);

  std::vector<SweepPosition> rebound, jounce;
  rebound.reserve(steps);
  jounce.reserve(steps);
  sweepDirection(solver, corner, vehicle, ride, 0.5 * total_travel, steps, -1, rebound, sweep.rebound_limit);
  sweepDirection(solver, corner, vehicle, ride, 0.5 * total_travel, steps, +1, jounce, sweep.jounce_limit);

  sweep.positions.reserve(rebound.size() + 1 + jounce.size());
  sweep.positions.insert(sweep.positions.end(), rebound.rbegin(), rebound.rend());
  sweep.ride_index = sweep.positions.size();
  sweep.positions.push_back(ride);
  sweep.positions.insert(sweep.positions.end(), jounce.begin(), jounce.end());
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

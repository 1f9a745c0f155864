#include <algorithm>

#include <ceres/jet.h>

#include "slasim/jet.hpp"
#include "slasim/vehicle_sensitivity.hpp"

namespace slasim {

namespace {
constexpr int kChunk = 30;  // derivatives per pass, as the corner's sensitivity
}

std::optional<VehicleSensitivity> vehicleSensitivity(const VehicleDesign& v, Feasibility* why) {
  VehicleSensitivity s;
  std::array<Problem, 2> problems;
  std::array<std::vector<double>, 2> starts;
  std::array<AxleRide<double>, 2> rides;
  for (int a = 0; a < 2; ++a) {
    const Design& d = a == 0 ? v.front : v.rear;
    s.coordinates[a] = allCoordinates(d);
    problems[a] = axleRideProblem(d, s.coordinates[a]);
    starts[a] = problems[a].start();
    const Feasibility f = axleRideAt(problems[a], starts[a].data(), rides[a]);
    if (why) *why = f;
    if (f != Feasibility::Ok) return std::nullopt;
  }
  const VehicleValues<double> at = vehicleValues(contribution(rides[0], v.front), contribution(rides[1], v.rear), v.vehicle, v.units);
  for (const VehicleValueInfo& i : kVehicleValueInfo)
    if (at.has(i.value)) {
      s.rows.push_back(i.value);
      s.values.push_back(at[i.value]);
    }
  using J = ceres::Jet<double, kChunk>;
  auto lift = [](const AxleRide<double>& r) {
    AxleRide<J> out;
    out.wheel_rate = J(r.wheel_rate);
    out.roll_travel = J(r.roll_travel);
    if (r.bar_twist) out.bar_twist = J(*r.bar_twist);
    out.roll_center_height = J(r.roll_center_height);
    out.half_track = J(r.half_track);
    if (r.anti_dive) out.anti_dive = J(*r.anti_dive);
    if (r.anti_squat) out.anti_squat = J(*r.anti_squat);
    if (r.anti_lift) out.anti_lift = J(*r.anti_lift);
    return out;
  };
  // Each axle's coordinates in passes of kChunk, the other axle held (its values as constants).
  for (int a = 0; a < 2; ++a) {
    const std::vector<Variable>& coordinates = s.coordinates[a];
    s.jacobian[a].assign(s.rows.size(), std::vector<double>(coordinates.size(), 0.0));
    std::vector<J> x(coordinates.size());
    for (std::size_t first = 0; first < coordinates.size(); first += kChunk) {
      const std::size_t last = std::min(coordinates.size(), first + kChunk);
      for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = i >= first && i < last ? J(starts[a][i], static_cast<int>(i - first)) : J(starts[a][i]);
      AxleRide<J> moved;
      const Feasibility f = axleRideAt(problems[a], x.data(), moved);
      if (why) *why = f;
      if (f != Feasibility::Ok) return std::nullopt;
      const AxleRide<J> held = lift(rides[1 - a]);
      const VehicleValues<J> values = a == 0 ? vehicleValues(contribution(moved, v.front), contribution(held, v.rear), v.vehicle, v.units)
                                             : vehicleValues(contribution(held, v.front), contribution(moved, v.rear), v.vehicle, v.units);
      for (std::size_t r = 0; r < s.rows.size(); ++r)
        for (std::size_t i = first; i < last; ++i) s.jacobian[a][r][i] = values[s.rows[r]].v[static_cast<int>(i - first)];
    }
    // In the file's coordinates (a right-hand corner's lateral ones mirrored).
    const Design& d = a == 0 ? v.front : v.rear;
    for (std::size_t i = 0; i < coordinates.size(); ++i)
      if (fileSign(d, coordinates[i]) < 0.0)
        for (std::vector<double>& row : s.jacobian[a]) row[i] = -row[i];
  }
  return s;
}

}  // namespace slasim

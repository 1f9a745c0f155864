// The car's rates and balance at ride height, from what each axle contributes (its wheel rate,
// roll stiffness, kinematic roll-centre height, track and anti values) and the car's weight,
// CG and tyres. Templated on the scalar: with Jets whose parts are the hard points of both
// axles the values carry their exact derivatives.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "slasim/constants.hpp"
#include "slasim/metric_info.hpp"
#include "slasim/scalar.hpp"
#include "slasim/vehicle_design.hpp"

namespace slasim {

enum class VehicleValue {
  RideRateFront,
  RideRateRear,
  RideFrequencyFront,
  RideFrequencyRear,
  RollStiffnessFront,
  RollStiffnessRear,
  RollStiffnessDistribution,
  RollAxisHeight,
  RollGradient,
  LltdFront,
  PitchStiffness,
  AntiDive,
  AntiSquat,
  AntiLift,
};
inline constexpr int kVehicleValueCount = 14;

// The unit of a vehicle value: a registry quantity (in the car's unit), or one of its own.
enum class VehicleUnit { Quantity, Hertz, DegreesPerG, MomentPerRadian };

struct VehicleValueInfo {
  VehicleValue value;
  std::string_view key;    // JSON key and target name
  std::string_view label;  // for people
  VehicleUnit unit;
  Quantity quantity;       // with VehicleUnit::Quantity
  int decimals;            // in the console
  std::string_view description;  // how it is computed (docs/vehicle.md)
};

inline constexpr std::array<VehicleValueInfo, kVehicleValueCount> kVehicleValueInfo = {{
    {VehicleValue::RideRateFront, "ride_rate_front", "ride rate, front (per wheel)", VehicleUnit::Quantity, Quantity::Stiffness, 1,
     "The front wheel rate at ride height in series with the tyre."},
    {VehicleValue::RideRateRear, "ride_rate_rear", "ride rate, rear (per wheel)", VehicleUnit::Quantity, Quantity::Stiffness, 1,
     "The rear wheel rate at ride height in series with the tyre."},
    {VehicleValue::RideFrequencyFront, "ride_frequency_front", "ride frequency, front", VehicleUnit::Hertz, Quantity::Ratio, 2,
     "sqrt(k g / W_corner) / 2 pi with the front ride rate and a front wheel's share of the weight."},
    {VehicleValue::RideFrequencyRear, "ride_frequency_rear", "ride frequency, rear", VehicleUnit::Hertz, Quantity::Ratio, 2,
     "The same at the rear."},
    {VehicleValue::RollStiffnessFront, "roll_stiffness_front", "roll stiffness, front", VehicleUnit::Quantity, Quantity::RollStiffness, 0,
     "The front axle's springs and bar, in series with its tyres (tyre rate x track^2 / 2 per radian)."},
    {VehicleValue::RollStiffnessRear, "roll_stiffness_rear", "roll stiffness, rear", VehicleUnit::Quantity, Quantity::RollStiffness, 0,
     "The same at the rear."},
    {VehicleValue::RollStiffnessDistribution, "roll_stiffness_distribution", "roll stiffness distribution (front)", VehicleUnit::Quantity,
     Quantity::Percent, 1, "100 K_front / (K_front + K_rear)."},
    {VehicleValue::RollAxisHeight, "roll_axis_height", "roll-axis height under the CG", VehicleUnit::Quantity, Quantity::Length, 3,
     "The line through the two axles' kinematic roll centres, at the CG's station."},
    {VehicleValue::RollGradient, "roll_gradient", "roll gradient", VehicleUnit::DegreesPerG, Quantity::Ratio, 3,
     "Body roll per g of lateral acceleration: (180/pi) W H / (K_front + K_rear - W H), K per radian, H the CG above the roll axis (negative with the CG below it)."},
    {VehicleValue::LltdFront, "lltd_front", "lateral load transfer distribution (front)", VehicleUnit::Quantity, Quantity::Percent, 1,
     "The front axle's share of the lateral load transfer: elastic through the roll stiffness, geometric through the roll centres."},
    {VehicleValue::PitchStiffness, "pitch_stiffness", "pitch stiffness", VehicleUnit::MomentPerRadian, Quantity::Ratio, 0,
     "2 (k_front a^2 + k_rear b^2), the ride rates about the CG's station."},
    {VehicleValue::AntiDive, "anti_dive", "anti-dive (front)", VehicleUnit::Quantity, Quantity::Percent, 1,
     "The front axle's anti-dive with the car's wheelbase, CG height and brake bias."},
    {VehicleValue::AntiSquat, "anti_squat", "anti-squat (rear)", VehicleUnit::Quantity, Quantity::Percent, 1,
     "The rear axle's anti-squat with its drive, the car's wheelbase and CG height."},
    {VehicleValue::AntiLift, "anti_lift", "anti-lift (rear)", VehicleUnit::Quantity, Quantity::Percent, 1,
     "The rear axle's anti-lift under braking with the car's brake bias."},
}};

constexpr const VehicleValueInfo& info(VehicleValue v) { return kVehicleValueInfo[static_cast<int>(v)]; }
std::optional<VehicleValue> vehicleValueFromName(std::string_view key);
// Its unit in the car's unit: "lbf/in", "Hz", "deg/g", "N·mm/rad".
std::string unitName(VehicleValue v, Units units);

// What one axle gives the car, at ride height.
template <typename T>
struct AxleContribution {
  T wheel_rate;         // one wheel, force per length (the spring's rate and preload through the linkage)
  T roll_stiffness;     // springs and bar of the axle, moment per degree (rigid tyres)
  T roll_center_height; // the kinematic roll centre above the ground
  T half_track;         // the contact point's distance from the centreline
  std::optional<T> anti;       // anti-dive (front) or anti-squat (rear), %
  std::optional<T> anti_lift;  // the rear's anti-lift under braking, %
};

template <typename T>
struct VehicleValues {
  std::array<T, kVehicleValueCount> values{};
  std::array<bool, kVehicleValueCount> defined{};
  // K_front + K_rear <= W H: the body's roll is not stable; the roll gradient and LLTD are then undefined.
  bool overturns = false;

  bool has(VehicleValue v) const { return defined[static_cast<int>(v)]; }
  const T& operator[](VehicleValue v) const { return values[static_cast<int>(v)]; }
  std::optional<T> get(VehicleValue v) const { return has(v) ? std::optional<T>(values[static_cast<int>(v)]) : std::nullopt; }
  void set(VehicleValue v, const T& x, bool ok = true) {
    values[static_cast<int>(v)] = x;
    defined[static_cast<int>(v)] = ok && std::isfinite(value(x));
  }
  void set(VehicleValue v, const std::optional<T>& x) {
    if (x) set(v, *x);
  }
};

namespace detail {

// Two springs in series; a rigid (absent) second one leaves the first.
template <typename T>
T inSeries(const T& k, const std::optional<double>& other) {
  if (!other) return k;
  return k * constant<T>(*other) / (k + constant<T>(*other));
}

}  // namespace detail

template <typename T>
VehicleValues<T> vehicleValues(const AxleContribution<T>& f, const AxleContribution<T>& r, const VehicleParameters& p, Units units) {
  using std::sqrt;
  using V = VehicleValue;
  const T w = constant<T>(p.weight), L = constant<T>(p.wheelbase);
  const T a = constant<T>(p.a()), b = constant<T>(p.b());
  const T g = constant<T>(gravity(units));
  const T two_pi = constant<T>(2.0 * kPi);
  VehicleValues<T> v;
  const T ride_front = detail::inSeries(f.wheel_rate, p.tyre_rate), ride_rear = detail::inSeries(r.wheel_rate, p.tyre_rate);
  v.set(V::RideRateFront, ride_front);
  v.set(V::RideRateRear, ride_rear);
  // Each wheel's sprung mass is W_c / g, W_c that wheel's share of the weight.
  const T corner_front = w * constant<T>(p.weight_front / 200.0);
  const T corner_rear = w * constant<T>((1.0 - p.weight_front / 100.0) / 2.0);
  v.set(V::RideFrequencyFront, sqrt(ride_front * g / corner_front) / two_pi, ride_front > constant<T>(0));
  v.set(V::RideFrequencyRear, sqrt(ride_rear * g / corner_rear) / two_pi, ride_rear > constant<T>(0));
  // Roll stiffness per radian: the axle's springs and bar in series with its tyres, whose
  // vertical rates act at half the track each side: k_t t^2 / 2.
  const T per_degree = constant<T>(kDegreesPerRadian);
  auto rollPerRadian = [&](const AxleContribution<T>& x) {
    const T springs = x.roll_stiffness * per_degree;
    if (!p.tyre_rate) return springs;
    const T track = constant<T>(2) * x.half_track;
    const T tyres = constant<T>(*p.tyre_rate) * track * track / constant<T>(2);
    return springs * tyres / (springs + tyres);
  };
  const T k_front = rollPerRadian(f), k_rear = rollPerRadian(r);
  v.set(V::RollStiffnessFront, k_front / per_degree);
  v.set(V::RollStiffnessRear, k_rear / per_degree);
  v.set(V::RollStiffnessDistribution, constant<T>(100) * k_front / (k_front + k_rear));
  const T axis = f.roll_center_height + (r.roll_center_height - f.roll_center_height) * a / L;
  v.set(V::RollAxisHeight, axis);
  const T arm = constant<T>(p.cg_height) - axis;  // H: the CG above the roll axis
  const T net = k_front + k_rear - w * arm;       // the roll stiffness left after the CG's own moment
  v.overturns = !(net > constant<T>(0));
  v.set(V::RollGradient, per_degree * w * arm / net, !v.overturns);
  const T track_front = constant<T>(2) * f.half_track, track_rear = constant<T>(2) * r.half_track;
  const T dw_front = w / track_front * (arm * k_front / net + b / L * f.roll_center_height);
  const T dw_rear = w / track_rear * (arm * k_rear / net + a / L * r.roll_center_height);
  v.set(V::LltdFront, constant<T>(100) * dw_front / (dw_front + dw_rear), !v.overturns);
  v.set(V::PitchStiffness, constant<T>(2) * (ride_front * a * a + ride_rear * b * b));
  v.set(V::AntiDive, f.anti);
  v.set(V::AntiSquat, r.anti);
  v.set(V::AntiLift, r.anti_lift);
  return v;
}

}  // namespace slasim

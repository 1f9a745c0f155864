#include <fmt/format.h>

#include "slasim/plausibility.hpp"
#include "slasim/vehicle_analysis.hpp"

namespace slasim {

namespace {

// The usual ranges of a car's ride frequency and roll gradient: from a soft road car (about
// 1 Hz, 4-5 deg/g in the worst of them) to a stiff winged racer (4-5 Hz, 0.2 deg/g). Outside
// them the likeliest cause is a number in another unit (350 lbf/in typed as 350 N/mm).
constexpr double kLowestRideFrequency = 0.5, kHighestRideFrequency = 6.0;
constexpr double kLowestRollGradient = 0.1, kHighestRollGradient = 5.0;

}  // namespace

std::vector<VehicleFinding> checkVehiclePlausibility(const VehicleDesign& v, const VehicleValues<double>& values) {
  std::vector<VehicleFinding> out;
  const std::string force = v.units == Units::Inch ? "lbf" : "N";
  auto springOf = [&](Axle axle) {
    const AxleSource& s = v.source(axle);
    return std::pair{s, s.prefix + "actuation.spring.rate"};
  };
  for (Axle axle : {Axle::Front, Axle::Rear}) {
    const VehicleValue f = axle == Axle::Front ? VehicleValue::RideFrequencyFront : VehicleValue::RideFrequencyRear;
    if (!values.has(f)) continue;
    const double hz = values[f];
    if (hz >= kLowestRideFrequency && hz <= kHighestRideFrequency) continue;
    const auto [source, field] = springOf(axle);
    const Design& d = v.axle(axle);
    out.push_back({source.file, field,
                   fmt::format("gives a {} ride frequency of {:.2f} Hz, outside the usual {}-{} Hz: is the spring rate ({:g} {}) or the "
                               "car's vehicle.weight ({:g} {}) in another unit?",
                               name(axle), hz, kLowestRideFrequency, kHighestRideFrequency, *d.layout.actuation.rate,
                               unitName(Quantity::Stiffness, v.units), v.vehicle.weight, force)});
  }
  if (values.has(VehicleValue::RollGradient)) {
    const double g = values[VehicleValue::RollGradient];
    if (!(g >= kLowestRollGradient && g <= kHighestRollGradient)) {
      std::string rates;
      for (Axle axle : {Axle::Front, Axle::Rear}) {
        const ActuationLayout& a = v.axle(axle).layout.actuation;
        rates += fmt::format("{}{} spring {:g} {}", rates.empty() ? "" : ", ", name(axle), *a.rate, unitName(Quantity::Stiffness, v.units));
        if (a.bar_rate) rates += fmt::format(" and bar {:g} {}", *a.bar_rate, unitName(Quantity::RollStiffness, v.units));
      }
      out.push_back({v.vehicle_file, "vehicle.weight",
                     fmt::format("gives a roll gradient of {:.3g} deg/g, outside the usual {}-{} deg/g: is the weight ({:g} {}) or a rate "
                                 "({}) in another unit?",
                                 g, kLowestRollGradient, kHighestRollGradient, v.vehicle.weight, force, rates)});
    }
  } else if (values.overturns) {
    out.push_back({v.vehicle_file, "vehicle.cg_height",
                   "puts the CG so far above the roll axis that the springs cannot hold the body in roll (K_front + K_rear <= W H): "
                   "the roll gradient and the load transfer distribution are undefined"});
  }
  return out;
}

}  // namespace slasim

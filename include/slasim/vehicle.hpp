// Vehicle values that the anti-features, steering and packaging need.
#pragma once

#include <optional>
#include <string_view>

namespace slasim {

enum class Axle { Front, Rear };
// Where the brake or drive torque of this axle is reacted: `Outboard` at the wheel (hub-mounted
// brakes, hub motors), `Inboard` by the chassis (inboard brakes, chassis-mounted differential).
enum class Reaction { None, Inboard, Outboard };

struct Vehicle {
  Axle axle = Axle::Front;
  double wheelbase = 0.0;         // design length unit
  double cg_height = 0.0;         // design length unit
  double brake_bias_front = 60.0; // percent of brake force on the front axle
  Reaction brakes = Reaction::Outboard;
  Reaction drive = Reaction::None;
  std::optional<double> rim_radius;  // inner radius of the rim, design length unit (packaging)
};

std::string_view name(Axle a);
std::string_view name(Reaction r);
std::optional<Axle> axleFromName(std::string_view s);
std::optional<Reaction> reactionFromName(std::string_view s);

}  // namespace slasim

// VehicleDesign: everything a vehicle file holds (a front and a rear axle joined by the car's
// mass, its centre of gravity and its tyres), as plain values. Parsing lives in src/io.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "slasim/design.hpp"

namespace slasim {

// The car as the vehicle values see it: all of the weight sprung, one tyre rate for all four.
struct VehicleParameters {
  double wheelbase = 0.0;     // between the two axle files' origins, length unit
  double weight = 0.0;        // the car with driver, force unit (lbf | N)
  double weight_front = 50.0; // % of the weight on the front axle
  double cg_height = 0.0;     // above the ground, length unit
  std::optional<double> tyre_rate;         // vertical rate of one tyre, force per length; none: rigid tyres
  std::optional<double> brake_bias_front;  // %; none: each axle file's own (or its default)

  // The CG's distance behind the front axle (a) and ahead of the rear one (b).
  double a() const { return wheelbase * (1.0 - weight_front / 100.0); }
  double b() const { return wheelbase - a(); }
};

// One step of a body motion: heave (length, positive with the body toward the ground), pitch
// (deg, nose down positive), roll (deg, ISO 8855: the left side up), rack (length, positive
// toward the car's left; the front axle's).
struct BodyStep {
  double heave = 0.0;
  double pitch = 0.0;
  double roll = 0.0;
  double rack = 0.0;
};

// A named schedule of body steps (`analysis.motions`): roll with steer, dive with steer, ...
struct NamedMotion {
  std::string name;
  std::vector<BodyStep> steps;
};

struct BodyMotionSettings {
  double heave = 1.0;  // each pure motion runs from -value to +value
  double pitch = 2.0;
  double roll = 3.0;
  int steps = 10;      // equal steps each way
  std::vector<NamedMotion> motions;
};

// Where an axle's design was read: its own file, or the vehicle file under the axle's key.
struct AxleSource {
  std::string file;    // the file its fields are in
  std::string prefix;  // "" for a file of its own, "front." or "rear." inline
  std::string given;   // as the vehicle file gives it: the path, or "inline"
};

struct VehicleDesign {
  std::string name;
  std::string description;
  std::string vehicle_file;  // the vehicle file's path (or label), named in its findings
  Units units = Units::Inch;
  Design front;  // each axle in its own file frame; vehicle.wheelbase, cg_height and the brake bias are the car's
  Design rear;
  AxleSource front_source, rear_source;
  VehicleParameters vehicle;
  BodyMotionSettings analysis;

  const Design& axle(Axle a) const { return a == Axle::Front ? front : rear; }
  const AxleSource& source(Axle a) const { return a == Axle::Front ? front_source : rear_source; }
};

// Standard gravity in the design's length unit per second squared.
inline double gravity(Units units) { return units == Units::Inch ? 9.80665 / 0.0254 : 9806.65; }

}  // namespace slasim

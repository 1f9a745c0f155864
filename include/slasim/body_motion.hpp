// The body's motions: the car's body heaves, pitches and rolls about the ground point under its
// centre of gravity, and each of the four wheels is solved on its own at the wheel travel that
// puts its lowest point on the ground.
//
// Body axes are the slasim axes with their origin on the design ground under the CG: a front
// axle point X_f sits at X_f + (0, 0, a), a rear one at X_r - (0, 0, b). After pitch theta (nose
// down positive) and then roll phi (ISO 8855), the ground's upward normal in body axes is
// n = (sin phi cos theta, cos phi cos theta, -sin theta), and heave z (the body toward the
// ground) puts the ground at {X : n.X = z}. In its own axle's frame a front corner's lowest point
// C therefore meets n.C = z - a n_z, a rear one's n.C = z + b n_z. A right wheel is the left
// corner model seeing the mirrored normal (-n_x, n_y, n_z), at the rack's mirror -r.
#pragma once

#include <array>
#include <string_view>

#include "slasim/metrics.hpp"
#include "slasim/travel_solver.hpp"
#include "slasim/vehicle_design.hpp"

namespace slasim {

enum class Wheel { FrontLeft, FrontRight, RearLeft, RearRight };
inline constexpr std::array<Wheel, 4> kWheels = {Wheel::FrontLeft, Wheel::FrontRight, Wheel::RearLeft, Wheel::RearRight};
inline constexpr std::array<std::string_view, 4> kWheelNames = {"front_left", "front_right", "rear_left", "rear_right"};
constexpr std::string_view name(Wheel w) { return kWheelNames[static_cast<int>(w)]; }
constexpr Axle axleOf(Wheel w) { return w == Wheel::FrontLeft || w == Wheel::FrontRight ? Axle::Front : Axle::Rear; }
constexpr bool isRight(Wheel w) { return w == Wheel::FrontRight || w == Wheel::RearRight; }

// The ground of a body step as one wheel's corner model sees it: its lowest point C (in the
// model's frame) lies on the ground when dot(normal, C) == height.
struct WheelGround {
  Vec3<double> normal;
  double height = 0.0;
  double rack = 0.0;  // the rack displacement of the wheel's left-hand corner model
};

WheelGround wheelGround(const BodyStep& step, Wheel wheel, const VehicleParameters& vehicle);

// Solves the corner model at the ground's rack for the lower-arm angle that puts its lowest point
// on the ground, by Newton's method on n.C(angle) - height with the exact slope, from `angle`
// (the neighbouring position's solution, or 0 at ride height). On Ok, `angle` and `pose` hold the
// solution; otherwise the reason the wheel cannot reach that ground.
Reach solveOnGround(const Corner<double>& corner, const WheelGround& ground, double& angle, Pose<double>& pose);

}  // namespace slasim

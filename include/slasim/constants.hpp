// Numerical constants of the core, named once (as Sophus' Constants<Scalar> does).
#pragma once

#include <cmath>

namespace slasim {

inline constexpr double kPi = M_PI;
inline constexpr double kDegreesPerRadian = 180.0 / M_PI;
inline constexpr double kRadiansPerDegree = M_PI / 180.0;

// A homogeneous point farther than this many length units from the origin counts as at
// infinity; the metrics that stay finite in that limit (roll-centre height, anti-features) are
// computed from its direction and do not care.
inline constexpr double kFarAway = 1e9;

// A direction (a, b) whose first component satisfies a^2 <= kNearlyZeroSquared (a^2 + b^2)
// is treated as having a = 0: b / a is then not a finite number.
inline constexpr double kNearlyZeroSquared = 1e-24;

// Two values closer than this, relative to the larger of 1 and their size, differ by round-off:
// the arithmetic's error, far below any physical effect (a derivative of 1e-16 where a
// statistic does not depend on a coordinate, samples of a statistic no coordinate moves).
inline constexpr double kRoundOff = 1e-10;

// How exactly a solve puts a position at its motion value (travel, roll balance), in the
// design's length unit.
inline constexpr double kSolveTolerance = 1e-11;

// Two angles (radians) closer than this, relative to 1 + |angle|, are the same angle. At a
// binding the travel goes as the square root of the angle still to go, so a binding found to
// this angle is good to about 1e-7 of the length unit in travel.
inline constexpr double kSameAngle = 1e-15;

// The largest step of the lower-arm angle in one solver iteration (radians): the arm moves on
// a circle, and an unbounded step could land on the far side of it.
inline constexpr double kMaxAngleStep = 0.05;

}  // namespace slasim

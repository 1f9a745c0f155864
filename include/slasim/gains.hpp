// Exact derivatives of every metric of a motion with respect to its variable at its ride
// position (wheel travel 0, rack centred, no roll): the `gain` statistic. See exactGains()
// in motions.hpp; for T = Jet the gains carry exact hard-point derivatives too.
#pragma once

#include "slasim/motions.hpp"

namespace slasim {

// `inputs` are the ride position's lower-arm angles (one for heave, two for steer and roll),
// lifted to T when T carries derivatives (liftInputs). Only the `wanted` metrics' gains.
template <typename T>
Metrics<T> rideGains(Motion motion, const Corner<T>& corner, const MotionParams& params, const T* inputs, const MetricSet& wanted = {}) {
  return withMotionSystem(motion, [&](auto tag) {
    return exactGains<decltype(tag)::template System>(corner, params, inputs, constant<T>(0), wanted);
  });
}

}  // namespace slasim

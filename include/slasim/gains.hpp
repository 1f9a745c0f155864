// Exact derivatives of every metric of a motion with respect to its variable at its ride
// position (wheel travel 0, rack centred, no roll): the `gain` statistic. See exactGains()
// in motions.hpp; for T = Jet the gains carry exact hard-point derivatives too.
#pragma once

#include "slasim/motions.hpp"

namespace slasim {

// `inputs` are the ride position's lower-arm angles (one for heave, two for steer and roll),
// lifted to T when T carries derivatives (liftInputs).
template <typename T>
Metrics<T> rideGains(Motion motion, const Corner<T>& corner, const MotionParams& params, const T* inputs) {
  const T zero = constant<T>(0);
  switch (motion) {
    case Motion::Heave: return exactGains<HeaveSystem>(corner, params, inputs, zero);
    case Motion::Steer: return exactGains<SteerSystem>(corner, params, inputs, zero);
    case Motion::Roll: break;
  }
  return exactGains<RollSystem>(corner, params, inputs, zero);
}

}  // namespace slasim

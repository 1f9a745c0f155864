// Exact derivatives of every metric of a motion with respect to its variable: exactGains() at
// any solved position, rideGains() at its ride position (wheel travel 0, rack centred, no roll):
// the `gain` statistic. For T = Jet the gains carry exact hard-point derivatives too.
#pragma once

#include <ceres/jet.h>

#include "slasim/jet.hpp"
#include "slasim/motions.hpp"

namespace slasim {

// d metric / d q of every metric of the motion at inputs x and motion variable q (a solved
// position, its inputs in T), exact: with a Jet over (x, q), F_x dx/dq = -F_q and
// dm/dq = m_x dx/dq + m_q. For T = Jet this nests, so gains carry hard-point derivatives too.
template <template <typename> class System, typename T>
Metrics<T> exactGains(const Corner<T>& corner, const MotionParams& params, const T* x, const T& q, const MetricSet& wanted = {}) {
  constexpr int N = System<T>::kInputs;
  using J = ceres::Jet<T, N + 1>;
  const Corner<J> lifted = widen<J>(corner);
  const System<J> system{lifted, params};
  J xj[N];
  for (int i = 0; i < N; ++i) xj[i] = J(x[i], i);
  const J qj(q, N);
  // The state's workspace, one per thread: a state of nested Jets is some 100 kB of zeros to
  // construct, as much as the solve that fills it (each solve writes every part it reads).
  thread_local AxleState<J> s;
  Metrics<T> gains;
  if (system.state(xj, qj, s) != Assembly::Ok) return gains;  // all undefined
  std::array<J, N> f;
  system.residuals(s, qj, f.data());
  T fx[N * N];
  std::array<T, N> minus_fq;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) fx[i * N + j] = f[i].v[j];
    minus_fq[i] = -f[i].v[N];
  }
  const std::array<T, N> dxdq = detail::solveSmall<T, T, N>(fx, minus_fq);
  const Metrics<J> m = system.metrics(s, qj, wanted);
  for (int k = 0; k < kMetricCount; ++k) {
    if (!m.defined[k]) continue;
    T g = m.values[k].v[N];
    for (int j = 0; j < N; ++j) g += m.values[k].v[j] * dxdq[j];
    gains.set(static_cast<Metric>(k), g);
  }
  return gains;
}

// `inputs` are the ride position's lower-arm angles (one for heave, two for steer and roll),
// lifted to T when T carries derivatives (liftInputs). Only the `wanted` metrics' gains.
template <typename T>
Metrics<T> rideGains(Motion motion, const Corner<T>& corner, const MotionParams& params, const T* inputs, const MetricSet& wanted = {}) {
  return withMotionSystem(motion, [&](auto tag) {
    return exactGains<decltype(tag)::template System>(corner, params, inputs, constant<T>(0), wanted);
  });
}

// The double gains are compiled once, in analysis.cpp, not in every file that reads a sweep.
extern template Metrics<double> rideGains(Motion, const Corner<double>&, const MotionParams&, const double*, const MetricSet&);

}  // namespace slasim

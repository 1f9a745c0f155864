// The seam every motion plugs into. A motion drives one variable q (wheel travel, rack, roll
// angle) and holds constraints F(x, q) = 0 on dependent inputs x (the lower-arm angles of the
// corners it moves). Each motion is a small system, templated on the scalar:
//
//   Assembly state(const T* x, const T& q, AxleState<T>&)   the poses at x (closed form)
//   void residuals(const AxleState<T>&, const T& q, T* F)     the held constraints
//   Metrics<T> metrics(const AxleState<T>&, const T& q, const MetricSet& wanted)
//                                                             what the motion reports (the wanted metrics)
//
// Solving is done in double (sweep.cpp); the generic functions below then give, for any
// scalar, the exact implicit-function derivatives: a position lifted to Jets by one Newton
// step (liftInputs), and d metric / d q at a position (exactGains, in gains.hpp: the one user of
// ceres/jet.h here, which brings Eigen; the files that only name motions do not parse it).
#pragma once

#include <array>

#include "slasim/axle.hpp"
#include "slasim/roll.hpp"
#include "slasim/steer.hpp"

namespace slasim {

// The poses a motion moves: `left` is the corner (heave) or the left wheel; `right` is the
// right wheel as a pose of the left corner model (steer, roll): mirror it for body axes.
template <typename T>
struct AxleState {
  Pose<T> left;
  Pose<T> right;
};

// What a motion's metrics need besides the corner: fixed for a design.
struct MotionParams {
  Vehicle vehicle;
  double rack = 0.0;    // heave: the rack held while the wheel travels
  SteerGeometry steer;  // steer
};

template <typename T>
struct HeaveSystem {
  static constexpr int kInputs = 1;
  const Corner<T>& corner;
  const MotionParams& params;

  Assembly state(const T* x, const T&, AxleState<T>& s) const {
    return poseAt(corner, Inputs<T>{x[0], constant<T>(params.rack)}, s.left);
  }
  void residuals(const AxleState<T>& s, const T& q, T* f) const { f[0] = s.left.travel - q; }
  Metrics<T> metrics(const AxleState<T>& s, const T&, const MetricSet& wanted = {}) const {
    return cornerMetrics(corner, params.vehicle, s.left, wanted);
  }
};

// The axle motions see the two corners through an AxleModel (axle.hpp); the right wheel is a pose
// of the right corner's left-hand model.
template <typename T>
struct SteerSystem {
  static constexpr int kInputs = 2;
  AxleModel<T> axle;
  const MotionParams& params;

  Assembly state(const T* x, const T& q, AxleState<T>& s) const {
    const Assembly a = poseAt(*axle.left, Inputs<T>{x[0], q}, s.left);
    return a != Assembly::Ok ? a : poseAt(*axle.right, Inputs<T>{x[1], -q}, s.right);
  }
  // Both contact points stay on the ride-height ground.
  void residuals(const AxleState<T>& s, const T&, T* f) const {
    f[0] = s.left.travel;
    f[1] = s.right.travel;
  }
  Metrics<T> metrics(const AxleState<T>& s, const T& q, const MetricSet& wanted = {}) const {
    return steerMetrics(*axle.left, params.vehicle, params.steer, s.left, s.right, q, steerRates(*axle.left, s.left, s.right, wanted),
                        wanted);
  }
};

template <typename T>
struct RollSystem {
  static constexpr int kInputs = 2;
  AxleModel<T> axle;
  const MotionParams& params;

  Assembly state(const T* x, const T&, AxleState<T>& s) const {
    const Assembly a = poseAt(*axle.left, Inputs<T>{x[0], constant<T>(0)}, s.left);
    return a != Assembly::Ok ? a : poseAt(*axle.right, Inputs<T>{x[1], constant<T>(0)}, s.right);
  }
  void residuals(const AxleState<T>& s, const T& q, T* f) const { rollResiduals(*axle.left, s.left, s.right, q, f); }
  Metrics<T> metrics(const AxleState<T>& s, const T& q, const MetricSet& wanted = {}) const {
    return rollMetrics(*axle.left, s.left, s.right, q, wanted);
  }
};

// The one place where a motion's name meets its constraint set: calls `f` with a tag whose
// member template `System` is the motion's system (HeaveSystem, ...), so that generic code
// (gains, the objective's lifts) is written once for every motion. A new motion adds its system
// above and one case here.
template <template <typename> class S>
struct SystemTag {
  template <typename T>
  using System = S<T>;
};

template <typename F>
decltype(auto) withMotionSystem(Motion motion, F&& f) {
  switch (motion) {
    case Motion::Heave: return f(SystemTag<HeaveSystem>{});
    case Motion::Steer: return f(SystemTag<SteerSystem>{});
    case Motion::Roll: break;
  }
  return f(SystemTag<RollSystem>{});
}

namespace detail {

// Solves the N x N system a y = b (N = 1 or 2; a row-major) for any scalar.
template <typename T, typename A, int N>
std::array<T, N> solveSmall(const A* a, const std::array<T, N>& b) {
  if constexpr (N == 1) {
    return {b[0] / a[0]};
  } else {
    const auto det = a[0] * a[3] - a[1] * a[2];
    return {(b[0] * a[3] - b[1] * a[1]) / det, (a[0] * b[1] - a[2] * b[0]) / det};
  }
}

}  // namespace detail

// The position x0 (solved in double, with Jacobian dF/dx `jacobian`, row-major) lifted to the
// scalar T by one Newton step in T: the value moves by ~1e-12, the derivative parts become the
// exact derivatives of the inputs with respect to whatever T differentiates (the hard points).
// `s` is the solve's workspace, and holds the state at the lifted inputs on return: a state of
// Jets is kilobytes of zeros to construct, so a caller lifting many positions passes one.
template <template <typename> class System, typename T>
bool liftInputs(const Corner<T>& corner, const MotionParams& params, const double* x0, const double* jacobian, double q,
                T* x, AxleState<T>& s) {
  constexpr int N = System<T>::kInputs;
  const System<T> system{corner, params};
  T start[N];
  for (int i = 0; i < N; ++i) start[i] = constant<T>(x0[i]);
  const T qt = constant<T>(q);
  if (system.state(start, qt, s) != Assembly::Ok) return false;
  std::array<T, N> f;
  system.residuals(s, qt, f.data());
  const std::array<T, N> step = detail::solveSmall<T, double, N>(jacobian, f);
  for (int i = 0; i < N; ++i) x[i] = start[i] - step[i];
  return system.state(x, qt, s) == Assembly::Ok;
}

}  // namespace slasim

// Targets on the loads in the members ("motion": "loads", docs/loads.md): what such a target
// reads at one solved pose, for any scalar (the objective's Jets carry its derivatives), and its
// statistic over the sweep of its case's motion in double (the optimizer's re-analysis, the page).
#pragma once

#include <optional>
#include <vector>

#include "slasim/analysis.hpp"
#include "slasim/loads_analysis.hpp"
#include "slasim/targets.hpp"

namespace slasim {

enum class LoadSample { Defined, Undefined, NoEquilibrium };

// The value a load target reads at a position of its case's sweep, the design's corner there
// `under` (cornerUnderLoad; of `corner`, the design's, moved or not): the member's
// axial force (tension +; the spring's spring_force, compression +), its magnitude for max_abs, or
// its buckling safety factor, which is defined in compression only.
template <typename T>
LoadSample loadTargetValue(const Design& d, const Corner<T>& corner, const CornerUnderLoad<T>& under, const LoadTarget& lt, T& out) {
  using std::abs;
  const LoadCase& lc = d.loads[lt.load_case];
  const Vec3<T> force = Vec3<T>::of(lc.force.x, lc.force.y, lc.force.z), moment = Vec3<T>::of(lc.moment.x, lc.moment.y, lc.moment.z);
  const std::optional<bool> at_centre = foreAftAtCentre(d.vehicle, lc);
  MemberLoads<T> l;
  if (solveCornerLoads(corner, under, force, moment, at_centre.value_or(false), l) != Equilibrium::Ok || !l.has(lt.member))
    return LoadSample::NoEquilibrium;
  const int i = static_cast<int>(lt.member);
  if (lt.quantity == LoadQuantity::BucklingSafetyFactor) {
    const Tube* tube = d.tubes.of(lt.member);
    if (!tube || !(value(l.force[i]) < 0.0)) return LoadSample::Undefined;
    out = constant<T>(kPi * kPi * tube->modulus * tube->inertia()) / (l.length[i] * l.length[i] * -l.force[i]);
    return LoadSample::Defined;
  }
  const T f = lt.member == Member::Spring ? l.spring_force : l.force[i];
  out = lt.magnitude ? T(abs(f)) : f;
  return LoadSample::Defined;
}

// A load target's statistic from its samples over its case's sweep: those where it is defined
// (a buckling factor only where the member is compressed), and the ride position's value.
template <typename T>
std::optional<T> loadStatistic(const Target& t, const std::vector<CurveSample<T>>& defined, const std::optional<T>& ride) {
  const bool reads_ride = t.statistic == Statistic::Static || t.statistic == Statistic::MaxAbsChange;
  if (reads_ride && !ride) return std::nullopt;
  if (t.statistic == Statistic::Gain) return std::nullopt;  // the readers refuse it
  return curveStatistic(t.statistic, defined, ride ? *ride : constant<T>(0), constant<T>(0), t.window);
}

// A load target's statistic over the sweep of its case's motion in `analysis` (complete), or
// empty where it is undefined (no equilibrium, a buckling factor with the member never
// compressed, or the motion not analysed).
std::optional<double> loadTargetStatistic(const Design& d, const Analysis& analysis, const Target& t);

}  // namespace slasim

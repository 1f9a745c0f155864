// The loads of a design: each load case's equilibrium (loads.hpp) at every position of its
// motion's sweep (heave, steer or roll), each member's stress and buckling safety factor in its
// tube, and the worst case and position of each member. docs/loads.md gives the definitions and
// signs.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "slasim/design.hpp"
#include "slasim/loads.hpp"
#include "slasim/sweep.hpp"

namespace slasim {

// A member's tube values at one pose.
struct TubeValues {
  double stress = 0.0;                   // force / area, signed (tension +)
  std::optional<double> buckling;        // pi^2 E I / (L^2 |F|), in compression only
  std::optional<double> yield_factor;    // yield / |stress|, with a yield strength and a stress
};

struct LoadPosition {
  double at = 0.0;      // the motion variable: wheel travel (heave), rack (steer), roll angle in deg (roll)
  double travel = 0.0;  // the corner's wheel travel there (heave: `at`)
  MemberLoads<double> loads;
  std::array<std::optional<TubeValues>, kMemberCount> tube{};   // members with a tube
};

struct CaseLoads {
  LoadCase load_case;           // slasim frame, left corner (as the design holds it)
  bool fore_aft_at_centre = false;  // its fore-aft part acts at the wheel centre (inboard reaction)
  std::vector<LoadPosition> positions;  // its motion's sweep's, in the order of the motion variable

  Motion motion() const { return load_case.motion; }
};

// Where a member's value is at its worst: which case, which position.
struct Extreme {
  double value = 0.0;
  std::size_t load_case = 0;
  double at = 0.0;  // the position's motion variable, of that case's motion
};

struct MemberSummary {
  std::optional<Extreme> tension;      // the largest force > 0
  std::optional<Extreme> compression;  // the most negative force < 0
  std::optional<Extreme> buckling;     // the smallest buckling safety factor
  std::optional<Extreme> yield;        // the smallest yield safety factor
};

struct LoadsAnalysis {
  std::vector<CaseLoads> cases;
  unsigned present = 0;  // bit i: member i carries an axial force (the same at every position)
  std::array<MemberSummary, kMemberCount> summary{};

  bool has(Member m) const { return (present >> static_cast<int>(m)) & 1u; }
  // Extremes over one case only (the console's member x case table).
  MemberSummary caseSummary(std::size_t load_case, Member m) const;
};

// Where the equilibrium fails: the case, the position (its motion's variable) and why.
struct LoadsProblem {
  std::size_t load_case = 0;
  double at = 0.0;
  Equilibrium why = Equilibrium::Ok;
};

// The sweeps a design's cases are taken over, by motion (null where the motion was not run).
using LoadSweeps = std::array<const Sweep*, kMotionCount>;

// Whether a case's fore-aft part (slasim z) acts at the wheel centre: braking (z < 0) follows
// `vehicle.brakes`, traction (z > 0) `vehicle.drive`; `inboard` moves it to the wheel centre.
// Empty when the axle cannot react it (brakes or drive `none`).
std::optional<bool> foreAftAtCentre(const Vehicle& vehicle, const LoadCase& load_case);

// The stress and safety factors of a member of `tube` carrying `force` at `length`.
TubeValues tubeValues(const Tube& tube, double force, double length);

// The cases at every position of their motions' sweeps of `corner` (the design's). On a problem
// the result holds the cases up to it and `problem` says where; a case whose fore-aft part the
// axle cannot react is taken at the contact point (the readers refuse it first), one whose
// motion has no sweep is a problem (Equilibrium::NoMotion).
struct LoadsResult {
  LoadsAnalysis analysis;
  std::optional<LoadsProblem> problem;
};
LoadsResult analyzeLoads(const Design& design, const Corner<double>& corner, const LoadSweeps& sweeps,
                         const std::vector<LoadCase>& cases, const Tubes& tubes);
// Heave alone (cases of the other motions are problems).
LoadsResult analyzeLoads(const Design& design, const Corner<double>& corner, const Sweep& heave,
                         const std::vector<LoadCase>& cases, const Tubes& tubes);

// The design's corner is the right wheel of its steer and roll sweeps (a right-hand design).
bool loadsOnRightWheel(const Design& design, Motion motion);

}  // namespace slasim

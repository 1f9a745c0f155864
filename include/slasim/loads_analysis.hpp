// The loads of a design: each load case's equilibrium (loads.hpp) at every position of the heave
// sweep, each member's stress and buckling safety factor in its tube, and the worst case and
// position of each member. docs/loads.md gives the definitions and signs.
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
  double travel = 0.0;
  MemberLoads<double> loads;
  std::array<std::optional<TubeValues>, kMemberCount> tube{};   // members with a tube
};

struct CaseLoads {
  LoadCase load_case;           // slasim frame, left corner (as the design holds it)
  bool fore_aft_at_centre = false;  // its fore-aft part acts at the wheel centre (inboard reaction)
  std::vector<LoadPosition> positions;  // the heave sweep's, rebound first
};

// Where a member's value is at its worst: which case, which position.
struct Extreme {
  double value = 0.0;
  std::size_t load_case = 0;
  double travel = 0.0;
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

// Where the equilibrium fails: the case, the position and why.
struct LoadsProblem {
  std::size_t load_case = 0;
  double travel = 0.0;
  Equilibrium why = Equilibrium::Ok;
};

// Whether a case's fore-aft part (slasim z) acts at the wheel centre: braking (z < 0) follows
// `vehicle.brakes`, traction (z > 0) `vehicle.drive`; `inboard` moves it to the wheel centre.
// Empty when the axle cannot react it (brakes or drive `none`).
std::optional<bool> foreAftAtCentre(const Vehicle& vehicle, const LoadCase& load_case);

// The stress and safety factors of a member of `tube` carrying `force` at `length`.
TubeValues tubeValues(const Tube& tube, double force, double length);

// The cases at every position of `heave` (the design's heave sweep of `corner`). On a problem the
// result holds the cases up to it and `problem` says where; a case whose fore-aft part the axle
// cannot react is taken at the contact point (the readers refuse it first).
struct LoadsResult {
  LoadsAnalysis analysis;
  std::optional<LoadsProblem> problem;
};
LoadsResult analyzeLoads(const Design& design, const Corner<double>& corner, const Sweep& heave,
                         const std::vector<LoadCase>& cases, const Tubes& tubes);

}  // namespace slasim

#include "slasim/loads_analysis.hpp"

#include "slasim/load_targets.hpp"

#include <cmath>

#include "slasim/constants.hpp"

namespace slasim {

std::optional<Member> memberFromName(std::string_view s) {
  for (int i = 0; i < kMemberCount; ++i)
    if (kMemberNames[i] == s) return static_cast<Member>(i);
  return std::nullopt;
}

double Tube::area() const {
  const double id = inner();
  return kPi * (od * od - id * id) / 4.0;
}

double Tube::inertia() const {
  const double id = inner();
  return kPi * (od * od * od * od - id * id * id * id) / 64.0;
}

std::optional<bool> foreAftAtCentre(const Vehicle& vehicle, const LoadCase& load_case) {
  const double fz = load_case.force.z;
  if (fz == 0.0) return false;
  const Reaction r = fz < 0.0 ? vehicle.brakes : vehicle.drive;
  if (r == Reaction::None) return std::nullopt;
  return r == Reaction::Inboard;
}

namespace {

// What a tube's values need of it, worked out once: 1 / A, pi^2 E I, and yield x A.
struct TubeConstants {
  double inverse_area = 0.0;
  double euler = 0.0;
  std::optional<double> yield_force;

  explicit TubeConstants(const Tube& t)
      : inverse_area(1.0 / t.area()), euler(kPi * kPi * t.modulus * t.inertia()) {
    if (t.yield) yield_force = *t.yield * t.area();
  }

  // Written in place: a TubeValues built aside and copied in was loaded back as 16-byte words
  // from its 1-byte flags' stores, which cannot be forwarded (half the time of the loads).
  void fill(TubeValues& v, double force, double length) const {
    v.stress = force * inverse_area;
    v.buckling.reset();
    v.yield_factor.reset();
    if (force == 0.0) return;
    // One division for both: 1 / (L^2 |F|).
    const double l2 = length * length, inverse = 1.0 / (l2 * std::abs(force));
    if (force < 0.0) v.buckling = euler * inverse;
    if (yield_force) v.yield_factor = *yield_force * l2 * inverse;
  }
};

}  // namespace

TubeValues tubeValues(const Tube& tube, double force, double length) {
  TubeValues v;
  TubeConstants(tube).fill(v, force, length);
  return v;
}

namespace {

// The members that can carry a tube: the rigid two-force members (not the spring).
bool tubular(Member m) { return m != Member::Spring; }

void keepExtreme(std::optional<Extreme>& e, double value, std::size_t load_case, double travel, bool larger) {
  if (!e || (larger ? value > e->value : value < e->value)) e = Extreme{value, load_case, travel};
}

void addToSummary(MemberSummary& s, const LoadPosition& p, Member m, std::size_t load_case) {
  const double f = p.loads[m];
  if (f > 0.0) keepExtreme(s.tension, f, load_case, p.at, true);
  if (f < 0.0) keepExtreme(s.compression, f, load_case, p.at, false);
  if (const auto& t = p.tube[static_cast<int>(m)]) {
    if (t->buckling) keepExtreme(s.buckling, *t->buckling, load_case, p.at, false);
    if (t->yield_factor) keepExtreme(s.yield, *t->yield_factor, load_case, p.at, false);
  }
}

// The members of a `present` mask, in order.
struct MemberList {
  std::array<int, kMemberCount> index{};
  int count = 0;
};

MemberList presentMembers(unsigned present) {
  MemberList l;
  for (int j = 0; j < kMemberCount; ++j)
    if ((present >> j) & 1u) l.index[l.count++] = j;
  return l;
}

}  // namespace

MemberSummary LoadsAnalysis::caseSummary(std::size_t load_case, Member m) const {
  MemberSummary s;
  if (load_case >= cases.size() || !has(m)) return s;
  for (const LoadPosition& p : cases[load_case].positions) addToSummary(s, p, m, load_case);
  return s;
}

bool loadsOnRightWheel(const Design& design, Motion motion) { return info(motion).both_wheels && design.side == Side::Right; }

LoadsResult analyzeLoads(const Design& design, const Corner<double>& corner, const Sweep& heave,
                         const std::vector<LoadCase>& cases, const Tubes& tubes) {
  LoadSweeps sweeps{};
  sweeps[static_cast<int>(Motion::Heave)] = &heave;
  return analyzeLoads(design, corner, sweeps, cases, tubes);
}

LoadsResult analyzeLoads(const Design& design, const Corner<double>& corner, const LoadSweeps& sweeps,
                         const std::vector<LoadCase>& cases, const Tubes& tubes) {
  LoadsResult result;
  LoadsAnalysis& a = result.analysis;
  // The tube of each member that has one (the rigid two-force members: not the spring).
  std::array<std::optional<TubeConstants>, kMemberCount> tube;
  for (int j = 0; j < kMemberCount; ++j)
    if (const Tube* t = tubes.of(static_cast<Member>(j)); t && tubular(static_cast<Member>(j))) tube[j].emplace(*t);
  MemberList members;
  // On a problem the summary is left empty (it is of complete cases only).
  const auto fail = [&](CaseLoads&& cl, std::size_t k, double at, Equilibrium why) {
    result.problem = LoadsProblem{k, at, why};
    a.cases.push_back(std::move(cl));
    a.summary = {};
  };
  a.cases.reserve(cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    CaseLoads cl;
    cl.load_case = cases[k];
    cl.fore_aft_at_centre = foreAftAtCentre(design.vehicle, cases[k]).value_or(false);
    const Motion motion = cases[k].motion;
    const Sweep* sweep = sweeps[static_cast<int>(motion)];
    if (!sweep || sweep->positions.empty()) {
      fail(std::move(cl), k, 0.0, Equilibrium::NoMotion);
      return result;
    }
    const bool right = loadsOnRightWheel(design, motion);
    // Each position is built where it is solved, its tubes filled and the summary taken from
    // it there, one pass over the positions: a resize would zero them all first (40 kB for 51,
    // more than L1 holds) and a separate summary pass read them back, each pass a cache miss a
    // line (a third of the loads' time beside the equilibrium).
    cl.positions.reserve(sweep->positions.size());
    for (const SweepPosition& sp : sweep->positions) {
      LoadPosition& p = cl.positions.emplace_back();
      const CornerUnderLoad<double> under = cornerUnderLoad(corner, motion, sp.state, sp.at, right);
      p.at = sp.at;
      p.travel = motion == Motion::Heave ? sp.at : under.pose->travel;
      const Equilibrium e = solveCornerLoads(corner, under, cl.load_case.force, cl.load_case.moment, cl.fore_aft_at_centre, p.loads);
      if (e != Equilibrium::Ok) {
        cl.positions.pop_back();
        fail(std::move(cl), k, sp.at, e);
        return result;
      }
      // The members present, listed again only where they change (they do not: the corner's
      // layout decides them), so that each position visits its own members only.
      if (p.loads.present != a.present || members.count == 0) members = presentMembers(p.loads.present);
      a.present = p.loads.present;
      for (int n = 0; n < members.count; ++n) {
        const int j = members.index[n];
        if (tube[j]) tube[j]->fill(p.tube[j].emplace(), p.loads.force[j], p.loads.length[j]);
        addToSummary(a.summary[j], p, static_cast<Member>(j), k);
      }
    }
    a.cases.push_back(std::move(cl));
  }
  return result;
}

std::optional<double> loadTargetStatistic(const Design& d, const Analysis& analysis, const Target& t) {
  if (!t.loads || t.loads->load_case >= d.loads.size()) return std::nullopt;
  const Motion motion = d.loads[t.loads->load_case].motion;
  const MotionResult* r = analysis.result(motion);
  if (!r) return std::nullopt;
  const Sweep& sweep = r->sweep;
  const bool right = loadsOnRightWheel(d, motion);
  std::vector<CurveSample<double>> samples;
  samples.reserve(sweep.positions.size());
  std::optional<double> ride;
  for (std::size_t k = 0; k < sweep.positions.size(); ++k) {
    const SweepPosition& p = sweep.positions[k];
    double v = 0.0;
    const LoadSample s = loadTargetValue(d, analysis.corner, cornerUnderLoad(analysis.corner, motion, p.state, p.at, right), *t.loads, v);
    if (s == LoadSample::NoEquilibrium) return std::nullopt;
    if (s != LoadSample::Defined) continue;
    samples.push_back({p.at, v, true});
    if (k == sweep.ride_index) ride = v;
  }
  return loadStatistic(t, samples, ride);
}

}  // namespace slasim

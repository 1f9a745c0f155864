#include "slasim/loads_analysis.hpp"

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

TubeValues tubeValues(const Tube& tube, double force, double length) {
  TubeValues v;
  v.stress = force / tube.area();
  if (force < 0.0) v.buckling = kPi * kPi * tube.modulus * tube.inertia() / (length * length * -force);
  if (tube.yield && v.stress != 0.0) v.yield_factor = *tube.yield / std::abs(v.stress);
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
  if (f > 0.0) keepExtreme(s.tension, f, load_case, p.travel, true);
  if (f < 0.0) keepExtreme(s.compression, f, load_case, p.travel, false);
  if (const auto& t = p.tube[static_cast<int>(m)]) {
    if (t->buckling) keepExtreme(s.buckling, *t->buckling, load_case, p.travel, false);
    if (t->yield_factor) keepExtreme(s.yield, *t->yield_factor, load_case, p.travel, false);
  }
}

}  // namespace

MemberSummary LoadsAnalysis::caseSummary(std::size_t load_case, Member m) const {
  MemberSummary s;
  if (load_case >= cases.size() || !has(m)) return s;
  for (const LoadPosition& p : cases[load_case].positions) addToSummary(s, p, m, load_case);
  return s;
}

LoadsResult analyzeLoads(const Design& design, const Corner<double>& corner, const Sweep& heave,
                         const std::vector<LoadCase>& cases, const Tubes& tubes) {
  LoadsResult result;
  LoadsAnalysis& a = result.analysis;
  a.cases.reserve(cases.size());
  for (std::size_t k = 0; k < cases.size(); ++k) {
    CaseLoads cl;
    cl.load_case = cases[k];
    cl.fore_aft_at_centre = foreAftAtCentre(design.vehicle, cases[k]).value_or(false);
    cl.positions.resize(heave.positions.size());
    for (std::size_t i = 0; i < heave.positions.size(); ++i) {
      const SweepPosition& sp = heave.positions[i];
      LoadPosition& p = cl.positions[i];
      p.travel = sp.at;
      const AppliedLoad<double> load = appliedLoad(sp.pose(), cl.load_case.force, cl.load_case.moment, cl.fore_aft_at_centre);
      const Equilibrium e = solveMemberLoads(corner, sp.pose(), load, p.loads);
      if (e != Equilibrium::Ok) {
        result.problem = LoadsProblem{k, sp.at, e};
        cl.positions.resize(i);
        a.cases.push_back(std::move(cl));
        return result;
      }
      a.present = p.loads.present;
      for (int j = 0; j < kMemberCount; ++j) {
        const Member m = static_cast<Member>(j);
        if (!p.loads.has(m)) continue;
        const auto [first, second] = memberEnds(corner, sp.pose(), m);
        p.length[j] = norm(second - first);
        if (!tubular(m)) continue;
        if (const Tube* t = tubes.of(m)) p.tube[j] = tubeValues(*t, p.loads[m], p.length[j]);
      }
    }
    a.cases.push_back(std::move(cl));
  }
  for (std::size_t k = 0; k < a.cases.size(); ++k)
    for (const LoadPosition& p : a.cases[k].positions)
      for (int j = 0; j < kMemberCount; ++j)
        if (a.has(static_cast<Member>(j))) addToSummary(a.summary[j], p, static_cast<Member>(j), k);
  return result;
}

}  // namespace slasim

#include "slasim/io/optimize_writer.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "slasim/io/analysis_writer.hpp"

namespace slasim::io {

using json = nlohmann::ordered_json;

namespace {
json number(double x) { return jsonNumber(x); }
}  // namespace

std::string optimizeResultJson(const Problem& p, const OptimizeResult& r, const std::string& mode, unsigned seed) {
  json out;
  out["mode"] = mode;
  out["seed"] = seed;
  out["units"] = std::string(name(p.design.units));
  out["frame"] = std::string(name(p.design.frame));
  out["all_met"] = r.all_met;
  out["evaluations"] = r.evaluations;
  out["seconds"] = r.seconds;
  out["movement"] = {{"normalized", r.movement}, {"length", r.movement_length}};
  json targets = json::array();
  for (std::size_t j = 0; j < p.targets.size(); ++j) {
    const Target& t = p.targets[j];
    json e = {{"motion", t.loads ? std::string("loads") : std::string(info(t.motion).name)},
              {"metric", t.loads ? t.loads->metricName() : std::string(info(t.metric).name)},
              {"statistic", t.loads ? t.loads->statisticName(t.statistic) : std::string(name(t.statistic))},
              {"unit", t.ref().unit(p.design.units)},
              {"desired", t.desired()},
              {"start", number(r.start_statistics[j])},
              {"result", number(r.result_statistics[j])},
              {"met", bool(r.met[j])},
              {"shortfall", number(t.shortfall(r.result_statistics[j]))}};
    if (t.window) e["window"] = {t.window->from, t.window->to};
    if (t.loads) e["case"] = t.loads->case_name;
    targets.push_back(e);
  }
  out["targets"] = targets;
  json variables = json::array();
  const std::vector<double> x0 = p.start();
  for (std::size_t i = 0; i < p.variables.size(); ++i) {
    const Variable& v = p.variables[i];
    const double from = inFileFrame(p.design, v, x0[i]), to = inFileFrame(p.design, v, r.x[i]);
    const double lo = inFileFrame(p.design, v, v.lower), hi = inFileFrame(p.design, v, v.upper);
    variables.push_back({{"coordinate", v.label},
                         {"start", from},
                         {"result", to},
                         {"change", to - from},
                         {"min", std::min(lo, hi)},
                         {"max", std::max(lo, hi)}});
  }
  out["variables"] = variables;
  json stages = json::array();
  for (const StageSummary& st : r.stages)
    stages.push_back({{"stage", st.stage},
                      {"merit_start", number(st.merit_start)},
                      {"merit_end", number(st.merit_end)},
                      {"evaluations", st.evaluations},
                      {"seconds", st.seconds},
                      {"termination", st.termination},
                      {"message", st.message}});
  out["stages"] = stages;
  out["cancelled"] = r.cancelled;
  json constraints = json::array();
  for (std::size_t i = 0; i < p.constraints.size(); ++i) {
    const Constraint& k = p.constraints[i];
    constraints.push_back({{"type", std::string(name(k.type))},
                           {"label", k.label()},
                           {"unit", k.isAngle() ? std::string("deg") : std::string(name(p.design.units))},
                           {"start_margin", number(r.start_margins[i])},
                           {"margin", number(r.result_margins[i])},
                           {"met", bool(r.constraint_met[i])}});
  }
  out["constraints"] = constraints;
  for (std::size_t j = 0; j < p.targets.size(); ++j) {
    if (!r.robust[j]) continue;
    const RobustCheck& c = *r.robust[j];
    const RobustSpec& rs = *p.targets[j].robust;
    out["targets"][j]["robust"] = {{"tolerance", rs.tolerance},
                                   {"distribution", rs.distribution == Distribution::Uniform ? "uniform" : "normal"},
                                   {"quantile", rs.quantile},
                                   {"linear", number(c.linear)},
                                   {"monte_carlo", number(c.monte_carlo)},
                                   {"standard_error", number(c.standard_error)},
                                   {"samples", c.samples},
                                   {"failed", c.failed},
                                   {"met", c.met}};
  }
  return jsonText(out);
}

std::string paretoJson(const Problem& p, const ParetoFront& f) {
  json points = json::array();
  for (const ParetoPoint& pt : f.points) {
    Design d = p.designAt(pt.x);
    points.push_back({{"a", number(pt.a)}, {"b", number(pt.b)}, {"met", pt.met}, {"design", designToJson(d)}});
  }
  const Target& a = p.targets[f.a];
  const Target& b = p.targets[f.b];
  json stages = json::array();
  for (const StageSummary& st : f.stages)
    stages.push_back({{"stage", st.stage}, {"evaluations", st.evaluations}, {"seconds", st.seconds}, {"termination", st.termination},
                      {"message", st.message}});
  json out = {{"units", std::string(name(p.design.units))},
              {"frame", std::string(name(p.design.frame))},
              {"pareto",
               {{"a", {{"index", f.a}, {"label", a.label()}, {"unit", a.ref().unit(p.design.units)}}},
                {"b", {{"index", f.b}, {"label", b.label()}, {"unit", b.ref().unit(p.design.units)}}},
                {"a_min", number(f.a_min)},
                {"a_max", number(f.a_max)},
                {"points", points}}},
              {"seconds", f.seconds},
              {"stages", stages}};
  return jsonText(out);
}

std::string paretoCsv(const Problem& p, const ParetoFront& f) {
  const Target& a = p.targets[f.a];
  const Target& b = p.targets[f.b];
  std::string out = fmt::format("{} [{}],{} [{}],met", a.label(), a.ref().unit(p.design.units), b.label(), b.ref().unit(p.design.units));
  for (const Variable& v : p.variables) out += fmt::format(",{} [{}]", v.label, name(p.design.units));
  out += "\n";
  for (const ParetoPoint& pt : f.points) {
    out += fmt::format("{},{},{}", pt.a, pt.b, pt.met ? "yes" : "no");
    for (std::size_t i = 0; i < pt.x.size(); ++i) out += fmt::format(",{}", inFileFrame(p.design, p.variables[i], pt.x[i]));
    out += "\n";
  }
  return out;
}

}  // namespace slasim::io

#include "io/optimize_writer.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "io/analysis_writer.hpp"

namespace slasim::io {

using json = nlohmann::ordered_json;

namespace {
json number(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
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
    json e = {{"motion", std::string(info(t.motion).name)},
              {"metric", std::string(info(t.metric).name)},
              {"statistic", std::string(name(t.statistic))},
              {"unit", t.ref().unit(p.design.units)},
              {"desired", t.desired()},
              {"start", number(r.start_statistics[j])},
              {"result", number(r.result_statistics[j])},
              {"met", bool(r.met[j])},
              {"shortfall", number(t.shortfall(r.result_statistics[j]))}};
    if (t.window) e["window"] = {t.window->from, t.window->to};
    targets.push_back(e);
  }
  out["targets"] = targets;
  json variables = json::array();
  const std::vector<double> x0 = p.start();
  for (std::size_t i = 0; i < p.variables.size(); ++i) {
    const Variable& v = p.variables[i];
    variables.push_back({{"coordinate", v.label},
                         {"start", x0[i]},
                         {"result", r.x[i]},
                         {"change", r.x[i] - x0[i]},
                         {"min", v.lower},
                         {"max", v.upper}});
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
  return jsonText(out);
}

}  // namespace slasim::io

#include "slasim/io/study_writer.hpp"

#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "slasim/io/analysis_writer.hpp"

namespace slasim::io {

using json = nlohmann::ordered_json;

namespace {
std::string statisticUnit(const StatisticRef& s, Units units) { return s.unit(units); }
std::string derivativeUnit(const StatisticRef& s, Units units) { return s.derivativeUnit(units); }
}  // namespace

std::string sensitivityJson(const Design& d, const Sensitivity& s) {
  json units = {{"length", std::string(name(d.units))}, {"statistics", json::object()}, {"jacobian", json::object()}};
  json statistics = json::array(), jacobian = json::array(), values = json::array();
  for (std::size_t i = 0; i < s.statistics.size(); ++i) {
    const std::string label = s.statistics[i].label();
    units["statistics"][label] = statisticUnit(s.statistics[i], d.units);
    units["jacobian"][label] = derivativeUnit(s.statistics[i], d.units);
    statistics.push_back(label);
    values.push_back(s.values[i]);
    jacobian.push_back(s.jacobian[i]);
  }
  json out = {{"name", d.name}, {"frame", std::string(name(d.frame))}, {"units", units}, {"coordinates", s.coordinates},
              {"statistics", statistics}, {"values", values}, {"jacobian", jacobian}};
  return jsonText(out);
}

std::string sensitivityCsv(const Design& d, const Sensitivity& s) {
  // The value in the statistic's unit; each derivative in that unit per length unit.
  std::string out = "statistic,value,unit,derivative unit";
  for (const std::string& c : s.coordinates) out += ",d/d " + c;
  out += "\n";
  for (std::size_t i = 0; i < s.statistics.size(); ++i) {
    out += fmt::format("{},{},{},{}", s.statistics[i].label(), s.values[i], statisticUnit(s.statistics[i], d.units),
                       derivativeUnit(s.statistics[i], d.units));
    for (double v : s.jacobian[i]) out += fmt::format(",{}", v);
    out += "\n";
  }
  return out;
}

std::string toleranceJson(const Design& d, const std::vector<StatisticRef>& statistics, const ToleranceSpec& spec,
                          double tolerance, const ToleranceResult& r) {
  json stats = json::object();
  for (std::size_t i = 0; i < statistics.size(); ++i) {
    const StatisticSummary& s = r.statistics[i];
    stats[statistics[i].label()] = {{"unit", statisticUnit(statistics[i], d.units)},
                                    {"nominal", s.nominal}, {"mean", s.mean}, {"std", s.std}, {"min", s.min},
                                    {"max", s.max},         {"p05", s.p05},   {"p95", s.p95}, {"linear_std", s.linear_std},
                                    {"constant", s.constant}};
  }
  json failed_by = {{"degenerate", r.failed_by[static_cast<int>(Feasibility::Degenerate)]},
                    {"cannot_assemble", r.failed_by[static_cast<int>(Feasibility::CannotAssemble)]},
                    {"metric_undefined", r.failed_by[static_cast<int>(Feasibility::MetricUndefined)]}};
  json out = {{"name", d.name},
              {"units", std::string(name(d.units))},
              {"samples", r.samples},
              {"failed", r.failed},
              {"failed_by", failed_by},
              {"tolerance", tolerance},
              {"distribution", spec.distribution == Distribution::Uniform ? "uniform" : "normal"},
              {"seed", spec.seed},
              {"statistics", stats}};
  return jsonText(out);
}

std::string scanCsv(const Design& d, const std::vector<StatisticRef>& statistics, const std::string& coordinate,
                    const std::vector<ScanRow>& rows) {
  std::string out = fmt::format("{} [{}]", coordinate, name(d.units));
  for (const StatisticRef& s : statistics) out += fmt::format(",{} [{}]", s.label(), statisticUnit(s, d.units));
  out += "\n";
  for (const ScanRow& row : rows) {
    if (row.feasibility != Feasibility::Ok) continue;
    out += fmt::format("{}", row.value);
    for (double v : row.statistics) out += fmt::format(",{}", v);
    out += "\n";
  }
  return out;
}

std::string scanJson(const Design& d, const std::vector<StatisticRef>& statistics, const std::string& coordinate,
                     const std::vector<ScanRow>& rows) {
  json units = {{"length", std::string(name(d.units))}, {"statistics", json::object()}};
  json labels = json::array();
  for (const StatisticRef& s : statistics) {
    labels.push_back(s.label());
    units["statistics"][s.label()] = statisticUnit(s, d.units);
  }
  json out_rows = json::array();
  for (const ScanRow& row : rows) {
    const bool ok = row.feasibility == Feasibility::Ok;
    json values = json::object();
    for (std::size_t i = 0; i < statistics.size(); ++i)
      values[statistics[i].label()] = ok && i < row.statistics.size() ? jsonNumber(row.statistics[i]) : json(nullptr);
    json r = {{"value", row.value}, {"ok", ok}};
    if (!ok) r["reason"] = std::string(describe(row.feasibility));
    r["statistics"] = values;
    out_rows.push_back(r);
  }
  json out = {{"name", d.name}, {"frame", std::string(name(d.frame))}, {"units", units},
              {"coordinate", coordinate}, {"statistics", labels}, {"rows", out_rows}};
  return jsonText(out);
}

}  // namespace slasim::io

#include "slasim/io/vehicle_writer.hpp"

#include <fmt/format.h>

#include "slasim/io/analysis_writer.hpp"

namespace slasim::io {

namespace {

using json = nlohmann::ordered_json;

// One body position: the motion's values, then each wheel's travel and heave metrics.
json positionJson(const VehicleDesign& v, const BodyPosition& p, const std::string& variable) {
  json out = json::object();
  if (!variable.empty()) out[variable] = jsonNumber(p.at);
  else out["step"] = static_cast<int>(p.at);
  out["heave"] = jsonNumber(p.step.heave);
  out["pitch"] = jsonNumber(p.step.pitch);
  out["roll"] = jsonNumber(p.step.roll);
  out["rack"] = jsonNumber(p.step.rack);
  for (Wheel w : kWheels) {
    const WheelPosition& wp = p.wheels[static_cast<int>(w)];
    const Design& d = v.axle(axleOf(w));
    json wheel = json::object();
    wheel["travel"] = jsonNumber(wp.travel);
    for (Metric m : motionColumns(Motion::Heave, d)) wheel[std::string(info(m).name)] = wp.metrics.has(m) ? jsonNumber(wp.metrics[m]) : json(nullptr);
    out[std::string(name(w))] = std::move(wheel);
  }
  return out;
}

json motionJson(const VehicleDesign& v, const BodyMotionResult& r) {
  json list = json::array();
  const std::string variable = r.kind == BodyMotionKind::Schedule ? "" : std::string(name(r.kind));
  for (const BodyPosition& p : r.positions) list.push_back(positionJson(v, p, variable));
  return list;
}

}  // namespace

json vehicleToJson(const VehicleDesign& v, const VehicleAnalysis& a) {
  json out;
  out["name"] = v.name;
  out["units"] = std::string(name(v.units));
  out["front"] = analysisToJson(v.front, a.front);
  out["rear"] = analysisToJson(v.rear, a.rear);
  json car = json::object();
  const VehicleParameters& p = v.vehicle;
  car["wheelbase"] = jsonNumber(p.wheelbase);
  car["weight"] = jsonNumber(p.weight);
  car["weight_front"] = jsonNumber(p.weight_front);
  car["cg_height"] = jsonNumber(p.cg_height);
  car["cg_behind_front_axle"] = jsonNumber(p.a());
  car["tyre_rate"] = jsonNumber(p.tyre_rate);
  car["brake_bias_front"] = jsonNumber(p.brake_bias_front);
  json units = json::object();
  for (const VehicleValueInfo& i : kVehicleValueInfo) {
    car[std::string(i.key)] = a.values ? jsonNumber(a.values->get(i.value)) : json(nullptr);
    units[std::string(i.key)] = unitName(i.value, v.units);
  }
  car["value_units"] = std::move(units);
  for (const BodyMotionResult& r : a.body) car[r.name] = motionJson(v, r);
  json motions = json::object();
  for (const BodyMotionResult& r : a.motions) motions[r.name] = motionJson(v, r);
  car["motions"] = std::move(motions);
  out["vehicle"] = std::move(car);
  return out;
}

std::string vehicleJson(const VehicleDesign& v, const VehicleAnalysis& a) { return jsonText(vehicleToJson(v, a)); }

std::string vehicleCsv(const VehicleDesign& v, const VehicleAnalysis& a) {
  const std::string length = unitName(Quantity::Length, v.units);
  std::string out = fmt::format("motion,position,heave [{0}],pitch [deg],roll [deg],rack [{0}]", length);
  std::array<std::vector<Metric>, 4> columns;
  for (Wheel w : kWheels) {
    const Design& d = v.axle(axleOf(w));
    columns[static_cast<int>(w)] = motionColumns(Motion::Heave, d);
    out += fmt::format(",{}.travel [{}]", name(w), length);
    for (Metric m : columns[static_cast<int>(w)]) out += fmt::format(",{}.{} [{}]", name(w), info(m).name, unitName(info(m).quantity, v.units));
  }
  out += "\n";
  auto number = [](double x) { return fmt::format("{}", x == 0.0 ? 0.0 : x); };
  auto rows = [&](const BodyMotionResult& r) {
    for (const BodyPosition& p : r.positions) {
      // A name with a comma or quote is quoted, as spreadsheets read it.
      std::string motion = r.name;
      if (motion.find_first_of(",\"\n") != std::string::npos) {
        std::string quoted = "\"";
        for (char c : motion) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
        motion = quoted + "\"";
      }
      out += fmt::format("{},{},{},{},{},{}", motion, number(p.at), number(p.step.heave), number(p.step.pitch), number(p.step.roll),
                         number(p.step.rack));
      for (Wheel w : kWheels) {
        const WheelPosition& wp = p.wheels[static_cast<int>(w)];
        out += "," + number(wp.travel);
        for (Metric m : columns[static_cast<int>(w)]) out += wp.metrics.has(m) ? "," + number(wp.metrics[m]) : std::string(",");
      }
      out += "\n";
    }
  };
  for (const BodyMotionResult& r : a.body) rows(r);
  for (const BodyMotionResult& r : a.motions) rows(r);
  return out;
}

std::string vehicleFileText(const VehicleDesign& v) {
  json out;
  out["name"] = v.name;
  if (!v.description.empty()) out["description"] = v.description;
  out["units"] = std::string(name(v.units));
  out["front"] = designToJson(v.front);
  out["rear"] = designToJson(v.rear);
  const VehicleParameters& p = v.vehicle;
  json car = {{"wheelbase", p.wheelbase}, {"weight", p.weight}, {"weight_front", p.weight_front}, {"cg_height", p.cg_height}};
  if (p.tyre_rate) car["tyre_rate"] = *p.tyre_rate;
  if (p.brake_bias_front) car["brake_bias_front"] = *p.brake_bias_front;
  out["vehicle"] = std::move(car);
  const BodyMotionSettings& s = v.analysis;
  json analysis = {{"heave", s.heave}, {"pitch", s.pitch}, {"roll", s.roll}, {"steps", s.steps}};
  if (!s.motions.empty()) {
    json motions = json::object();
    for (const NamedMotion& m : s.motions) {
      json steps = json::array();
      for (const BodyStep& b : m.steps) steps.push_back({{"heave", b.heave}, {"pitch", b.pitch}, {"roll", b.roll}, {"rack", b.rack}});
      motions[m.name] = std::move(steps);
    }
    analysis["motions"] = std::move(motions);
  }
  out["analysis"] = std::move(analysis);
  return jsonText(out);
}

std::string vehicleOptimizeJson(const VehicleProblem& p, const VehicleOptimizeResult& r) {
  json out;
  json targets = json::array();
  for (std::size_t j = 0; j < p.targets.size(); ++j) {
    const VehicleTarget& t = p.targets[j];
    targets.push_back({{"label", t.label()},
                       {"desired", t.goal.desired()},
                       {"unit", unitName(t.value, p.vehicle.units)},
                       {"start", jsonNumber(j < r.start_values.size() ? r.start_values[j] : NAN)},
                       {"result", jsonNumber(j < r.result_values.size() ? r.result_values[j] : NAN)},
                       {"met", j < r.met.size() && r.met[j]}});
  }
  out["targets"] = std::move(targets);
  json variables = json::array();
  std::size_t k = 0;
  for (int a = 0; a < 2; ++a) {
    const Design& d = a == 0 ? p.vehicle.front : p.vehicle.rear;
    for (const Variable& v : p.variables[a]) {
      variables.push_back({{"label", v.label},
                           {"start", jsonNumber(inFileFrame(d, v, r.start[k]))},
                           {"result", jsonNumber(inFileFrame(d, v, r.x[k]))}});
      ++k;
    }
  }
  out["variables"] = std::move(variables);
  out["all_met"] = r.all_met;
  out["termination"] = r.termination;
  out["evaluations"] = r.evaluations;
  out["seconds"] = r.seconds;
  return jsonText(out);
}

std::string vehicleSensitivityJson(const VehicleDesign& v, const VehicleSensitivity& s) {
  json rows = json::array();
  for (std::size_t r = 0; r < s.rows.size(); ++r) {
    json row = {{"value", std::string(info(s.rows[r]).key)}, {"at_design", jsonNumber(s.values[r])}, {"unit", unitName(s.rows[r], v.units)}};
    for (int a = 0; a < 2; ++a) {
      json by = json::object();
      for (std::size_t i = 0; i < s.coordinates[a].size(); ++i) by[s.coordinates[a][i].label] = jsonNumber(s.jacobian[a][r][i]);
      row[a == 0 ? "front" : "rear"] = std::move(by);
    }
    rows.push_back(std::move(row));
  }
  json out;
  out["name"] = v.name;
  out["units"] = std::string(name(v.units));
  out["derivatives"] = std::move(rows);
  return jsonText(out);
}

}  // namespace slasim::io

#include "slasim/targets.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace slasim {

std::string LoadTarget::metricName() const {
  if (quantity == LoadQuantity::BucklingSafetyFactor) return std::string(name(member)) + "_buckling_safety_factor";
  return std::string(name(member)) + "_force";
}

std::string LoadTarget::statisticName(Statistic s) const { return magnitude ? "max_abs" : std::string(name(s)); }

std::string StatisticRef::label() const {
  if (loads) return fmt::format("loads.{}.{}.{}", loads->case_name, loads->metricName(), loads->statisticName(statistic));
  const std::string base = std::string(info(metric).name) + "." + std::string(name(statistic));
  return motion == Motion::Heave ? base : std::string(info(motion).name) + "." + base;
}

std::string StatisticRef::unit(Units units) const {
  if (loads) {
    if (loads->quantity == LoadQuantity::BucklingSafetyFactor) return "";
    const std::string force = units == Units::Inch ? "lbf" : "N";
    return statistic == Statistic::Slope ? force + "/" + unitName(info(loads->motion).quantity, units) : force;
  }
  return statisticUnit(metric, statistic, motion, units);
}

std::string StatisticRef::derivativeUnit(Units units) const { return unit(units) + " per " + std::string(name(units)); }

std::string Target::label() const {
  std::string s = ref().label();
  if (window) s += fmt::format(" [{:g}, {:g}]", window->from, window->to);
  return s;
}

std::string Target::desired() const {
  if (value) return fmt::format("{:g} ± {:g}", *value, tolerance);
  if (min && max) return fmt::format("in [{:g}, {:g}]", *min, *max);
  if (min) return fmt::format("≥ {:g}", *min);
  return fmt::format("≤ {:g}", *max);
}

double Target::shortfall(double achieved) const {
  if (!std::isfinite(achieved)) return INFINITY;
  if (value) return std::max(0.0, std::abs(achieved - *value) - tolerance);
  double s = 0.0;
  if (min) s = std::max(s, *min - achieved);
  if (max) s = std::max(s, achieved - *max);
  return s;
}

bool Target::met(double achieved) const { return std::isfinite(achieved) && shortfall(achieved) <= 0.0; }

std::string_view name(ConstraintType t) {
  switch (t) {
    case ConstraintType::InsideWheel: return "inside_wheel";
    case ConstraintType::MinDistance: return "min_distance";
    case ConstraintType::MaxDistance: return "max_distance";
    case ConstraintType::OnPlane: return "on_plane";
    case ConstraintType::JointAngle: break;
  }
  return "joint_angle";
}

std::string Constraint::label() const {
  std::string s(name(type));
  for (HardPoint p : points) s += " " + std::string(name(p));
  return s;
}

std::vector<double> Problem::start() const {
  std::vector<double> x;
  for (const Variable& v : variables) x.push_back(design.hardpoints[v.point][v.axis]);
  return x;
}

HardPoints<double> Problem::hardpointsAt(const std::vector<double>& x) const {
  return applyVariables(design.hardpoints, variables, x.data());
}

Design Problem::designAt(const std::vector<double>& x) const {
  Design d = design;
  d.hardpoints = hardpointsAt(x);
  return d;
}

}  // namespace slasim

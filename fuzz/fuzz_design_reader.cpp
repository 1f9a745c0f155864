// libFuzzer target: the design reader (io::parseDesign), and for every design it accepts the
// analysis and the writers, as `slasim analyze --json --csv --steer-csv --roll-csv` runs them.
//
// Findings: any exception other than io::InputError / io::OutputError, an InputError message of
// more than one line or not naming the file, a sanitizer report, a leak, a timeout; JSON output
// that does not parse back; a non-finite number in the JSON or CSV text or one the JSON writer would
// silently turn into null (pose points, summary values, the cornering roll centre); a design
// written by io::designFileText that the reader refuses or reads back moved.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "json_mutator.hpp"
#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/analysis.hpp"

namespace slasim::fuzz {
namespace {

void requireFinitePoint(const Vec3<double>& p, const std::string& where) {
  requireFinite(p.x, where + ".x");
  requireFinite(p.y, where + ".y");
  requireFinite(p.z, where + ".z");
}

// The points the JSON writer lists at each position (analysis_writer.cpp, posePoints).
void requireFinitePose(const Pose<double>& p, const Corner<double>& c, const std::string& where) {
  withLinkage(c, p, [&](const auto&, const auto& s) {
    for (const auto& [point, x] : movingPoints(s)) requireFinitePoint(x, where + " " + std::string(name(point)));
  });
  requireFinitePoint(p.wheel_center, where + " wheel_center");
  requireFinitePoint(p.contact, where + " contact_patch");
  if (!c.actuation || c.actuation->layout.kind == ActuationKind::Strut) return;
  requireFinitePoint(p.actuation.outer, where + " actuation outer");
  if (c.actuation->layout.kind != ActuationKind::Rocker) return;
  requireFinitePoint(p.actuation.rod_inner, where + " rod.inner");
  requireFinitePoint(p.actuation.spring_end, where + " spring.rocker");
  if (!c.actuation->layout.bar) return;
  requireFinitePoint(p.actuation.bar_rocker, where + " anti_roll_bar.rocker");
  requireFinitePoint(p.actuation.bar_arm_end, where + " anti_roll_bar.arm_end");
}

void requireFiniteSweep(const MotionResult& r, const Corner<double>& c, const char* motion) {
  for (const SweepPosition& p : r.sweep.positions) {
    const std::string where = fmt::format("{} at {}", motion, p.at);
    requireFinite(p.at, where);
    for (int i = 0; i < kMetricCount; ++i) {
      const Metric m = static_cast<Metric>(i);
      if (p.metrics.has(m)) requireFinite(p.metrics[m], where + " " + std::string(info(m).name));
    }
    requireFinitePose(p.state.left, c, where + " (left)");
    if (r.sweep.motion != Motion::Heave) requireFinitePose(p.state.right, c, where + " (right)");
  }
}

// What `slasim analyze` refuses after the analysis (cli/analyze_command.cpp, requireComplete):
// a motion that binds before the end of its range is bad input, and nothing is written.
bool complete(const Analysis& a) {
  for (const MotionResult& r : a.motions)
    if (!r.complete()) return false;
  return true;
}

void checkRoundTrip(const Design& d) {
  const std::string text = io::designFileText(d);
  requireNoNonFiniteJsonText(text, "designFileText");
  Design back;
  try {
    back = io::parseDesign(text, "written.json");
  } catch (const io::InputError& e) {
    finding(std::string("a design written by designFileText does not read back: ") + e.what());
  }
  for (int i = 0; i < kHardPointCount; ++i) {
    const HardPoint p = static_cast<HardPoint>(i);
    if (d.points.has(p) != back.points.has(p)) finding(fmt::format("{} present in one of design / written design only", name(p)));
    if (!d.points.has(p)) continue;
    const Vec3<double> a = d.hardpoints[p], b = back.hardpoints[p];
    const double off = norm(a - b), scale = 1.0 + norm(a);
    if (!(off <= 1e-12 * scale)) finding(fmt::format("{} moved by {:g} in the written design", name(p), off));
  }
}

// The sanitizers make the analysis and the writers some ten times slower than a release build
// (0.3-1.7 ms a position, more on a loaded machine), and the reader accepts up to 1000 steps a
// side in each of three motions (6003 positions): designs with more than 1001 positions in all
// (the examples have about 110) are read but not analysed, so that the 10 s per-input limit
// flags hangs, not long sweeps. SLASIM_FUZZ_MAX_POSITIONS=N changes the limit, 0 lifts it.
long maxPositions() {
  static const long limit = [] {
    const char* env = std::getenv("SLASIM_FUZZ_MAX_POSITIONS");
    return env && *env ? std::atol(env) : 1001L;
  }();
  return limit;
}

long positions(const Design& d) {
  long n = 2L * d.analysis.steps + 1 + 2L * d.analysis.roll_steps + 1;
  if (d.steering) n += 2L * d.steering->steps + 1;
  return n;
}

void run(const std::string& text) {
  const Design design = io::parseDesign(text, "fuzz.json");
  checkRoundTrip(design);
  if (maxPositions() > 0 && positions(design) > maxPositions()) return;

  const Analysis a = analyze(design);
  if (!complete(a)) return;
  for (const SummaryItem& item : summaryItems(design, a))
    if (item.value) requireFinite(*item.value, "summary " + item.name);
  for (const CorneringRollCenter& rc : a.cornering) {
    requireFinite(rc.travel, "cornering roll centre travel");
    requireFinite(rc.roll_angle, "cornering roll centre roll_angle");
    if (rc.defined) {
      requireFinite(rc.lateral, "cornering roll centre lateral");
      requireFinite(rc.height, "cornering roll centre height");
    }
  }
  for (const MotionResult& r : a.motions) requireFiniteSweep(r, a.corner, std::string(info(r.motion()).name).c_str());

  const std::string json_text = io::analysisJson(design, a);
  requireNoNonFiniteJsonText(json_text, "analysisJson");
  try {
    (void)nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    finding(std::string("analysisJson wrote text that is not JSON: ") + e.what());
  }
  requireNoNonFiniteCsvText(io::analysisCsv(design, a), "analysisCsv");
  for (const MotionResult& r : a.motions)
    if (r.motion() != Motion::Heave)
      requireNoNonFiniteCsvText(io::motionCsv(design, r), "motionCsv (" + std::string(info(r.motion()).name) + ")");
}

}  // namespace
}  // namespace slasim::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  slasim::fuzz::expectOnlyInputErrors("fuzz.json", [&] { slasim::fuzz::run(text); });
  return 0;
}

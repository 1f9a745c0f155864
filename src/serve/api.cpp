#include "slasim/serve/api.hpp"

#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <future>
#include <system_error>

#include <fmt/format.h>

#include "slasim/api.hpp"
#include "slasim/corner.hpp"
#include "slasim/load_targets.hpp"
#include "slasim/io/analysis_writer.hpp"
#include "slasim/io/design_reader.hpp"
#include "slasim/io/json_reader.hpp"
#include "slasim/io/loads_reader.hpp"
#include "slasim/io/loads_writer.hpp"
#include "slasim/io/motion_limits.hpp"
#include "slasim/io/output_file.hpp"
#include "slasim/io/study_inputs.hpp"
#include "slasim/io/study_writer.hpp"
#include "slasim/io/targets_reader.hpp"
#include "slasim/report/design_plots.hpp"
#include "slasim/report/html_report.hpp"
#include "api_error.hpp"
#include "slasim/serve/plots_history.hpp"
#include "slasim/serve/request_checks.hpp"
#include "slasim/studies.hpp"
#include "slasim/vehicle_analysis.hpp"

namespace slasim::serve {

namespace {

using ojson = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

const std::string kRequest = "request";  // the label of a request body in reader messages

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

using io::jsonNumber;

Reply jsonReply(const ojson& j, int status = 200) { return Reply{status, io::jsonText(j)}; }

// A design given as JSON text, read through the facade; errors name the field under `prefix`
// ("design.hardpoints.upper_outer" in an envelope, "hardpoints.upper_outer" for a bare body).
Design readDesign(const std::string& text, const std::string& prefix) {
  if (text.size() > kMaxBodyBytes) throw ApiError(413, "", "request body larger than 1 MB");
  const std::string label = prefix.empty() ? "design" : prefix;
  try {
    return api::parseDesign(text, label).design;
  } catch (const io::InputError& e) {
    throw fromInputError(e, label, prefix);
  }
}

// A design already parsed (a member of a body read whole), read without going back to text.
Design parsedDesign(const nlohmann::json& j, const std::string& label) {
  try {
    return io::designFromJson(j, label);
  } catch (const io::InputError& e) {
    throw fromInputError(e, label, label);
  }
}

// The member `key` of an envelope, itself a design object.
Design designMember(const io::Field& root, const std::string& key) {
  try {
    root[key].requireObject();
  } catch (const io::InputError& e) {
    throw fromInputError(e, kRequest, "");
  }
  return parsedDesign(root.raw()[key], key);
}

// The member "targets" of an envelope, read against `design`.
Problem targetsMember(const Design& design, const nlohmann::json& targets) {
  try {
    return io::problemFromJson(design, targets, "targets");
  } catch (const io::InputError& e) {
    throw fromInputError(e, "targets", "targets");
  }
}

// Runs a body-checking step of the envelope (unknown keys, wrong types) with the request's label.
template <typename F>
auto checked(F&& f) {
  try {
    return f();
  } catch (const io::InputError& e) {
    throw fromInputError(e, kRequest, "");
  }
}

std::string fileName(const Design& d, const std::string& extension) {
  std::string s;
  for (char c : d.name) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
    if (keep) s += c;
    else if (!s.empty() && s.back() != '_') s += '_';
  }
  while (!s.empty() && s.back() == '_') s.pop_back();
  if (s.size() > 60) s.resize(60);
  return (s.empty() ? "design" : s) + extension;
}

Reply download(std::string body, const std::string& type, const std::string& name) {
  Reply r{200, std::move(body), type};
  r.headers.emplace_back("Content-Disposition", "attachment; filename=\"" + name + "\"");
  return r;
}

// The static values at ride height of one analysis, as the report's table lists them.
ojson staticRows(const Design& d, const Analysis& a, const Design& ref_design, const Analysis& ref) {
  ojson rows = ojson::array();
  for (int i = 0; i < kMetricCount; ++i) {
    const Metric m = static_cast<Metric>(i);
    if (!applies(m, Motion::Heave, d) || m == Metric::TrackChange || m == Metric::WheelbaseChange) continue;
    const bool ref_has = applies(m, Motion::Heave, ref_design) && ref.ride().has(m);
    rows.push_back({{"name", std::string(info(m).name)},
                    {"label", std::string(info(m).label)},
                    {"unit", unitName(info(m).quantity, d.units)},
                    {"value", a.ride().has(m) ? jsonNumber(a.ride()[m]) : ojson(nullptr)},
                    {"reference", ref_has ? jsonNumber(ref.ride()[m]) : ojson(nullptr)}});
  }
  return rows;
}

ojson summaryRows(const Design& d, const Analysis& a, const Design& ref_design, const Analysis& ref) {
  const std::vector<SummaryItem> ref_items = summaryItems(ref_design, ref);
  ojson rows = ojson::array();
  for (const SummaryItem& item : summaryItems(d, a)) {
    std::optional<double> ref_value;
    for (const SummaryItem& r : ref_items)
      if (r.name == item.name) ref_value = r.value;
    rows.push_back({{"name", item.name},
                    {"label", item.label},
                    {"unit", item.unit},
                    {"value", jsonNumber(item.value)},
                    {"reference", jsonNumber(ref_value)}});
  }
  return rows;
}

// Each target judged on the analysis as `optimize` judges its result (the same statistic).
ojson targetRows(const Design& d, const std::vector<Target>& targets, const Analysis& a, const Analysis& ref) {
  ojson rows = ojson::array();
  for (const Target& t : targets) {
    // A target on the loads reads the design's load cases (the reference's are the same file's).
    const std::optional<double> v = t.loads ? loadTargetStatistic(d, a, t) : a.statistic(t.motion, t.metric, t.statistic, t.window);
    const std::optional<double> r = t.loads ? loadTargetStatistic(d, ref, t) : ref.statistic(t.motion, t.metric, t.statistic, t.window);
    rows.push_back({{"label", t.label()},
                    {"desired", t.desired()},
                    {"unit", t.ref().unit(d.units)},
                    {"value", jsonNumber(v)},
                    {"reference", jsonNumber(r)},
                    {"met", v && t.met(*v)},
                    {"shortfall", v ? jsonNumber(t.shortfall(*v)) : ojson(nullptr)}});
  }
  return rows;
}

// The member forces of each of the design's load cases at ride height, beside the reference's
// under the same cases (null where it has no equilibrium): what the page's loads table shows. A
// steer or roll case at its zero position (rack centred, no roll) is the corner at ride height,
// the bar untwisted, so every case is solved there on the heave sweep's ride position.
ojson rideLoads(const Design& d, const Analysis& a, const Analysis& ref) {
  if (d.loads.empty() || !a.corner.actuation || a.heave().sweep.positions.empty()) return nullptr;
  const auto solve = [&](const Analysis& x, const LoadCase& c, MemberLoads<double>& l) {
    if (!x.corner.actuation || x.heave().sweep.positions.empty()) return false;
    const Pose<double>& pose = x.heave().sweep.ride().pose();
    return solveMemberLoads(x.corner, pose, appliedLoad(pose, c.force, c.moment, foreAftAtCentre(d.vehicle, c).value_or(false)), l) ==
           Equilibrium::Ok;
  };
  ojson cases = ojson::array();
  for (const LoadCase& c : d.loads) {
    MemberLoads<double> mine, theirs;
    const bool ok = solve(a, c, mine), ref_ok = solve(ref, c, theirs);
    ojson members = ojson::array();
    for (int i = 0; i < kMemberCount && ok; ++i) {
      const Member m = static_cast<Member>(i);
      if (!mine.has(m)) continue;
      const bool spring = m == Member::Spring;  // shown as the spring force, compression +
      members.push_back({{"name", spring ? std::string("spring_force") : std::string(name(m)) + "_force"},
                         {"label", spring ? std::string("spring (compression +)") : std::string(name(m))},
                         {"force", jsonNumber(spring ? mine.spring_force : mine.force[i])},
                         {"reference", ref_ok && theirs.has(m) ? jsonNumber(spring ? theirs.spring_force : theirs.force[i]) : ojson(nullptr)}});
    }
    cases.push_back({{"name", c.name}, {"members", members}});
  }
  return cases;
}

ojson renderedPlots(const std::vector<report::Plot>& plots) {
  ojson out = ojson::array();
  for (const report::Plot& p : plots) out.push_back({{"id", p.id}, {"title", p.title}, {"svg", report::renderSvg(p)}});
  return out;
}

// `s` as a JSON string. The plots are most of a /api/plots reply (100 kB of SVG) and nlohmann's
// writer, which decodes UTF-8 byte by byte, took longer than drawing them; every string here
// comes from our renderer over input that the JSON reader has already checked as valid UTF-8,
// so escaping quotes, backslashes and control characters is enough.
void appendJsonString(std::string& out, std::string_view s) {
  static const char* kHex = "0123456789abcdef";
  out += '"';
  std::size_t run = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c != '"' && c != '\\') continue;
    out.append(s, run, i - run);
    run = i + 1;
    if (c == '"') out += "\\\"";
    else if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else out += std::string("\\u00") + kHex[c >> 4] + kHex[c & 15];
  }
  out.append(s, run, s.size() - run);
  out += '"';
}

// Each plot's SVG. Drawing is most of the server's time for a page update, and each plot is
// drawn on its own: every other one is drawn on a second thread, so a two-core machine answers in
// about half the time.
std::vector<PlotText> drawnPlots(const std::vector<report::Plot>& plots) {
  std::vector<PlotText> drawn(plots.size());
  auto draw = [&](std::size_t first) {
    for (std::size_t i = first; i < plots.size(); i += 2) drawn[i] = {plots[i].id, report::renderSvg(plots[i])};
  };
  std::future<void> odd;
  try {
    odd = std::async(std::launch::async, draw, 1);
  } catch (const std::system_error&) {  // no thread to be had: draw them all here
    draw(1);
  }
  draw(0);
  if (odd.valid()) odd.get();
  return drawn;
}

// The plot of id `id` among `plots`, or null.
const PlotText* plotWithId(const std::vector<PlotText>* plots, const std::string& id) {
  if (plots)
    for (const PlotText& p : *plots)
      if (p.id == id) return &p;
  return nullptr;
}

// The plots as the JSON array, one per line: [{"id", "title", "svg"}, ...], or, for a plot that
// `since` (the plots of the reply the page shows) has with as many lines, {"id", "title",
// "lines": [[index, "text"], ...]} with the lines that changed (none for a plot the edit left
// as it was).
std::string plotsJson(const std::vector<report::Plot>& plots, const std::vector<PlotText>& drawn,
                      const std::vector<PlotText>* since) {
  std::size_t bytes = 16;
  for (const PlotText& p : drawn) bytes += p.svg.size() + p.svg.size() / 8 + 64;  // quotes and newlines escaped
  std::string out;
  out.reserve(bytes);
  out += "[\n";
  for (std::size_t i = 0; i < plots.size(); ++i) {
    out += "    {\"id\": ";
    appendJsonString(out, plots[i].id);
    out += ", \"title\": ";
    appendJsonString(out, plots[i].title);
    const PlotText* before = plotWithId(since, plots[i].id);
    const auto changed = before ? changedLines(before->svg, drawn[i].svg) : std::nullopt;
    if (changed) {
      out += ", \"lines\": [";
      for (std::size_t k = 0; k < changed->size(); ++k) {
        out += k ? ", [" : "[";
        out += std::to_string((*changed)[k].first);
        out += ", ";
        appendJsonString(out, (*changed)[k].second);
        out += ']';
      }
      out += ']';
    } else {
      out += ", \"svg\": ";
      appendJsonString(out, drawn[i].svg);
    }
    out += i + 1 < plots.size() ? "},\n" : "}\n";
  }
  out += "  ]";
  return out;
}

// The design's corner as the page's views draw it: each segment joins two hard points, named by
// their design-file fields, and has a kind for its colour (cornerSegments, corner.hpp).
ojson drawingJson(const Design& d) {
  ojson out = ojson::array();
  for (const LinkageSegment& s : cornerSegments(d.layout))
    out.push_back({{"a", io::designField(s.a)}, {"b", io::designField(s.b)}, {"kind", std::string(name(s.kind))}});
  return out;
}

std::string serverTiming(const std::vector<std::pair<const char*, double>>& phases) {
  std::string s;
  for (const auto& [name, ms] : phases) s += fmt::format("{}{};dur={:.3f}", s.empty() ? "" : ", ", name, ms);
  return s;
}

// What the page needs of a car: both axles in their design-file form (it edits one at a time) and
// the car's own values.
ojson vehicleSessionJson(const VehicleDesign& v) {
  const VehicleParameters& p = v.vehicle;
  return {{"name", v.name},
          {"front", io::designToJson(v.front)},
          {"rear", io::designToJson(v.rear)},
          {"front_drawing", drawingJson(v.front)},
          {"rear_drawing", drawingJson(v.rear)},
          {"front_file", v.front_source.given},
          {"rear_file", v.rear_source.given},
          {"wheelbase", p.wheelbase},
          {"weight", p.weight},
          {"weight_front", p.weight_front},
          {"cg_height", p.cg_height},
          {"tyre_rate", jsonNumber(p.tyre_rate)}};
}

}  // namespace

Api::Api(Session session) : session_(std::move(session)) {}

std::shared_ptr<const Analysed> Api::complete(const Design& design, const std::string& prefix) const {
  std::shared_ptr<const Analysed> kept = cache_.analysisOf(design);
  if (const auto limit = io::firstMotionLimit(design, kept->analysis, "analysis.travel"))
    throw ApiError(400, prefix.empty() ? limit->field : prefix + "." + limit->field, limit->problem);
  return kept;
}

Reply Api::session() const {
  const Design& d = session_.design;
  ojson points = ojson::array();
  for (int i = 0; i < kHardPointCount; ++i) {
    const HardPoint p = static_cast<HardPoint>(i);
    if (d.points.has(p)) points.push_back({{"name", std::string(name(p))}, {"field", io::designField(p)}});
  }
  ojson statistics = ojson::array();
  for (const StatisticRef& s : defaultStatistics(d.vehicle)) statistics.push_back(s.label());
  const bool has_file = !session_.design_path.empty();
  return jsonReply({{"version", "slasim 0.1.0"},
                    {"design", io::designToJson(d)},
                    {"file", has_file ? ojson(std::filesystem::path(session_.design_path).filename().string()) : ojson(nullptr)},
                    {"can_save", has_file},
                    {"targets", session_.targets ? ojson(*session_.targets) : ojson(nullptr)},
                    {"points", points},
                    {"drawing", drawingJson(d)},
                    {"statistics", statistics},
                    {"vehicle", session_.vehicle ? vehicleSessionJson(*session_.vehicle) : ojson(nullptr)}});
}

Reply Api::metadata() const {
  static const std::string text = io::jsonText(io::metadataToJson());  // the same for every design and session
  return Reply{200, text};
}

Reply Api::analyze(const std::string& body, bool with_plots) const {
  const Design design = readDesign(body, "");
  const std::shared_ptr<const Analysed> kept = complete(design, "");  // held: another request may evict it
  const Analysis& a = kept->analysis;
  if (!with_plots) return Reply{200, api::analysisJson(design, a)};
  ojson j = io::analysisToJson(design, a);
  j["plots"] = renderedPlots(report::designPlots(design, {{"design", &a, "#1f77b4", false}}));
  return jsonReply(j);
}

Reply Api::plots(const std::string& body) const {
  const Clock::time_point start = Clock::now();
  const nlohmann::json j = parseBody(body);
  const io::Field root(kRequest, j);
  checked([&] {
    root.allowOnly({"design", "reference", "targets", "since"});
    if (root.has("reference")) root["reference"].requireObject();
    if (root.has("targets")) root["targets"].requireObject();
    return 0;
  });
  // The reply whose plots the page shows (its "plots_id"): the plots are sent as their changes.
  const std::optional<std::string> since = checked([&] {
    const auto f = root.optional("since");
    return f ? std::optional<std::string>(f->string()) : std::nullopt;
  });
  const Design design = designMember(root, "design");
  // Without a reference the start design is the grey curve.
  const std::shared_ptr<const Analysed> ref =
      complete(j.contains("reference") ? parsedDesign(j["reference"], "reference") : session_.design, "reference");
  std::vector<Target> targets;
  if (j.contains("targets")) targets = targetsMember(design, j["targets"]).targets;
  const double parse_ms = msSince(start);

  const Clock::time_point analysed = Clock::now();
  const std::shared_ptr<const Analysed> mine = complete(design, "design");
  const Analysis& a = mine->analysis;
  const double analyze_ms = msSince(analysed);

  const Clock::time_point drawn = Clock::now();
  const std::vector<report::Plot> plotted =
      report::designPlots(design, {{"reference", &ref->analysis, "#8a8a8a", true}, {"design", &a, "#1f77b4", false}}, targets);
  std::vector<PlotText> svgs = drawnPlots(plotted);
  const auto shown = since ? history_.find(*since) : nullptr;
  const std::string plots = plotsJson(plotted, svgs, shown.get());
  const std::string plots_id = history_.keep(std::move(svgs));
  const double plots_ms = msSince(drawn);

  ojson out = {{"name", design.name},
               {"units", std::string(name(design.units))},
               {"frame", std::string(name(design.frame))},
               {"static", staticRows(design, a, ref->design, ref->analysis)},
               {"summary", summaryRows(design, a, ref->design, ref->analysis)},
               {"targets", targetRows(design, targets, a, ref->analysis)},
               {"loads", rideLoads(design, a, ref->analysis)},
               {"drawing", drawingJson(design)},
               {"plots_id", plots_id}};
  out["timing"] = {{"parse_ms", parse_ms}, {"analyze_ms", analyze_ms}, {"plots_ms", plots_ms}, {"server_ms", msSince(start)}};
  // The plots go last, spliced in as text (see appendJsonString).
  std::string text = io::jsonText(out);
  text.resize(text.size() - 2);  // "}\n"
  text.reserve(text.size() + plots.size() + 32);
  text += ",\n  \"plots\": ";
  text += plots;
  text += "\n}\n";
  Reply r(200, std::move(text));
  // The header also counts writing the JSON text, which the body's own figure cannot.
  r.headers.emplace_back("Server-Timing", serverTiming({{"parse", parse_ms}, {"analyze", analyze_ms}, {"plots", plots_ms},
                                                        {"total", msSince(start)}}));
  return r;
}

namespace {

// "pareto": {"a", "b", "points"?}: the two targets of a trade-off front, each an index into the
// targets' `targets` or a label, as `optimize --pareto A,B` names them; points 3 to 50.
std::optional<ParetoRequest> paretoMember(const io::Field& root, const Problem& problem) {
  const auto pareto = checked([&] { return root.optional("pareto"); });
  if (!pareto) return std::nullopt;
  ParetoRequest r;
  checked([&] {
    pareto->allowOnly({"a", "b", "points"});
    if (const auto n = pareto->optional("points")) {
      r.points = n->integer();
      if (r.points < 3 || r.points > 50) n->fail(fmt::format("must be a whole number from 3 to 50, not {}", r.points));
    }
    return 0;
  });
  auto target = [&](const char* key) {
    const std::string field = std::string("pareto.") + key;
    const io::Field f = checked([&] { return (*pareto)[key]; });
    const nlohmann::json& v = f.raw();
    std::string given;
    if (v.is_string()) {
      given = v.get<std::string>();
    } else if (v.is_number_integer() || v.is_number_unsigned()) {
      if (v.is_number_integer() && v.get<long long>() < 0)
        throw ApiError(400, field, fmt::format("{} is not a target index (0 to {})", v.dump(), problem.targets.size() - 1));
      given = v.dump();
    } else {
      throw ApiError(400, field, "must be a target's index in the targets (0-based) or its label (metric.statistic), not " +
                                     io::typeName(v));
    }
    try {
      return io::targetNamed(problem, given, "the targets", field);
    } catch (const io::InputError& e) {
      throw fromInputError(e, field, field);
    }
  };
  r.a = target("a");
  r.b = target("b");
  if (r.a == r.b) throw ApiError(400, "pareto.b", fmt::format("names targets[{}], as pareto.a does: a front needs two targets", r.a));
  return r;
}

}  // namespace

Reply Api::startOptimize(const std::string& body) {
  const nlohmann::json j = parseBody(body);
  const io::Field root(kRequest, j);
  checked([&] {
    root.allowOnly({"design", "targets", "options", "pareto"});
    root["targets"].requireObject();
    return 0;
  });
  const Design design = designMember(root, "design");
  Problem problem = targetsMember(design, j["targets"]);
  OptimizeOptions options;
  std::string mode = "smallest-change";
  checked([&] {
    if (const auto o = root.optional("options")) {
      o->allowOnly({"mode", "seed", "max_evaluations"});
      if (const auto m = o->optional("mode")) mode = m->word({"smallest-change", "least-squares"});
      if (const auto s = o->optional("seed")) {
        const int seed = s->integer();
        if (seed < 0) s->fail(fmt::format("must not be negative, not {}", seed));
        options.seed = static_cast<unsigned>(seed);
      }
      if (const auto e = o->optional("max_evaluations")) {
        options.max_evaluations = e->integer();
        if (options.max_evaluations < 1 || options.max_evaluations > 10000000)
          e->fail(fmt::format("must be a whole number from 1 to 10000000, not {}", options.max_evaluations));
      }
    }
    return 0;
  });
  options.mode = mode == "least-squares" ? OptimizeMode::LeastSquares : OptimizeMode::SmallestChange;
  std::string invalid;
  if (!options.isValid(&invalid)) throw ApiError(400, "options", invalid);
  const std::optional<ParetoRequest> pareto = paretoMember(root, problem);
  const std::optional<std::string> id = jobs_.start(std::move(problem), std::move(options), mode, pareto);
  if (!id) throw ApiError(409, "", "an optimization is already running: wait for it or cancel it (DELETE /api/optimize/JOB)");
  Reply r = jsonReply({{"job", *id}}, 202);
  r.headers.emplace_back("Location", "/api/optimize/" + *id);
  return r;
}

Reply Api::optimizeStatus(const std::string& id) const {
  const std::optional<std::string> s = jobs_.status(id);
  if (!s) throw ApiError(404, "", "no such optimize job: " + id);
  return Reply{200, *s};
}

Reply Api::cancelOptimize(const std::string& id) {
  // The search polls its stop at every evaluation, so it ends within milliseconds.
  if (!jobs_.cancel(id, std::chrono::milliseconds(2000))) throw ApiError(404, "", "no such optimize job: " + id);
  return optimizeStatus(id);
}

namespace {

// "metrics": ["camber.gain", ...] as a statistic list, or the defaults when absent.
std::vector<StatisticRef> metricsMember(const io::Field& root, const Design& design) {
  const auto list = checked([&] { return root.optional("metrics"); });
  if (!list) return defaultStatistics(design.vehicle);
  std::string joined;
  checked([&] {
    const std::size_t n = list->arraySize();
    if (n == 0) list->fail("lists no statistics");
    for (std::size_t i = 0; i < n; ++i) {
      const std::string s = list->at(i).string();
      if (s.find(',') != std::string::npos) list->at(i).fail("one statistic per entry (metric.statistic)");
      joined += (i ? "," : "") + s;
    }
    return 0;
  });
  try {
    return io::parseStatisticList(joined, design, "metrics");
  } catch (const io::InputError& e) {
    throw fromInputError(e, "metrics", "metrics");
  }
}

}  // namespace

Reply Api::sensitivity(const std::string& body) const {
  const nlohmann::json j = parseBody(body);
  const io::Field root(kRequest, j);
  checked([&] {
    root.allowOnly({"design", "metrics"});
    return 0;
  });
  const Design design = designMember(root, "design");
  const std::vector<StatisticRef> statistics = metricsMember(root, design);
  Feasibility why = Feasibility::Ok;
  const std::optional<Sensitivity> s = slasim::sensitivity(design, statistics, &why);
  if (!s) throw ApiError(400, "design", "cannot evaluate the design: " + std::string(describe(why)));
  return Reply{200, io::sensitivityJson(design, *s)};
}

Reply Api::scan(const std::string& body) const {
  const nlohmann::json j = parseBody(body);
  const io::Field root(kRequest, j);
  checked([&] {
    root.allowOnly({"design", "point", "axis", "from", "to", "steps", "metrics"});
    return 0;
  });
  const Design design = designMember(root, "design");
  const std::vector<StatisticRef> statistics = metricsMember(root, design);
  std::string point_name, axis;
  double from = 0.0, to = 0.0;
  int steps = 20;
  HardPoint point = HardPoint::UpperOuter;
  checked([&] {
    const io::Field p = root["point"];
    point_name = p.string();
    const auto hp = hardPointFromName(point_name);
    if (!hp) p.fail(fmt::format("unknown hard point \"{}\" (expected one of: {})", point_name, hardPointList()));
    if (!design.points.has(*hp)) p.fail(fmt::format("the design has no {} point", point_name));
    point = *hp;
    axis = root["axis"].word({"x", "y", "z"});
    if (point == HardPoint::ContactPatch && axis != (design.frame == Frame::Slasim ? "x" : "y"))
      p.fail("the contact patch may only move sideways (it stays on the ground below the wheel centre)");
    from = root["from"].number();
    to = root["to"].number();
    if (from == to) root["to"].fail("must differ from \"from\"");
    if (const auto s = root.optional("steps")) {
      steps = s->integer();
      // A page's table, not a batch job: the CLI's scan takes more.
      if (steps < 1 || steps > 1000) s->fail(fmt::format("must be a whole number from 1 to 1000, not {}", steps));
    }
    return 0;
  });
  const int file_axis = axis == "x" ? 0 : axis == "y" ? 1 : 2;
  const std::vector<ScanRow> rows = slasim::scan(design, statistics, point, file_axis, from, to, steps);
  const std::string coordinate = point_name + "." + axis;
  ojson labels = ojson::array(), units = ojson::array(), out_rows = ojson::array();
  for (const StatisticRef& s : statistics) {
    labels.push_back(s.label());
    units.push_back(s.unit(design.units));
  }
  int ok = 0;
  for (const ScanRow& r : rows) {
    const bool feasible = r.feasibility == Feasibility::Ok;
    ok += feasible ? 1 : 0;
    ojson values = ojson::array();
    for (double v : r.statistics) values.push_back(jsonNumber(v));
    out_rows.push_back({{"value", jsonNumber(r.value)},
                        {"feasible", feasible},
                        {"why", feasible ? ojson(nullptr) : ojson(std::string(describe(r.feasibility)))},
                        {"statistics", feasible ? values : ojson(nullptr)}});
  }
  if (ok == 0)
    throw ApiError(400, coordinate, fmt::format("no value in [{:g}, {:g}] can be evaluated: {}", from, to, describe(rows.front().feasibility)));
  return jsonReply({{"name", design.name},
                    {"frame", std::string(name(design.frame))},
                    {"coordinate", coordinate},
                    {"unit", std::string(name(design.units))},
                    {"statistics", labels},
                    {"statistic_units", units},
                    {"rows", out_rows}});
}

Reply Api::designFile(const std::string& body) const {
  const Design design = readDesign(body, "");
  return download(io::designFileText(design), "application/json", fileName(design, ".json"));
}

Reply Api::report(const std::string& body) const {
  const Design design = readDesign(body, "");
  const std::shared_ptr<const Analysed> kept = complete(design, "");  // held: another request may evict it
  const Analysis& a = kept->analysis;
  return download(report::analysisReport(design, a), "text/html; charset=utf-8", fileName(design, ".html"));
}

Reply Api::csv(const std::string& body) const {
  const Design design = readDesign(body, "");
  const std::shared_ptr<const Analysed> kept = complete(design, "");  // held: another request may evict it
  const Analysis& a = kept->analysis;
  return download(io::analysisCsv(design, a), "text/csv; charset=utf-8", fileName(design, ".csv"));
}

Reply Api::loads(const std::string& body) const {
  const Design design = readDesign(body, "");
  const std::shared_ptr<const Analysed> kept = complete(design, "");  // held: another request may evict it
  return Reply{200, io::loadsJson(design, io::loadsOf("design", design, kept->analysis))};
}

Reply Api::vehicle(const std::string& body) const {
  if (!session_.vehicle) throw ApiError(409, "", "the server was started with a design file, not a vehicle file: there is no car");
  const nlohmann::json j = parseBody(body);
  const io::Field root(kRequest, j);
  checked([&] {
    root.allowOnly({"front", "rear"});
    return 0;
  });
  VehicleDesign car = *session_.vehicle;
  for (Axle axle : {Axle::Front, Axle::Rear}) {
    const std::string key(name(axle));
    Design d = designMember(root, key.c_str());
    if (d.vehicle.axle != axle) throw ApiError(400, key + ".vehicle.axle", "must be \"" + key + "\": the car's " + key + " axle");
    // The car's own values are the vehicle file's: an axle edited to another is refused, as the
    // reader refuses an axle file that differs (the page shows the error; nothing is overridden).
    const VehicleParameters& p = car.vehicle;
    for (const auto& [field, given, of_car] : {std::tuple{"wheelbase", d.vehicle.wheelbase, p.wheelbase},
                                               std::tuple{"cg_height", d.vehicle.cg_height, p.cg_height},
                                               std::tuple{"brake_bias_front", d.vehicle.brake_bias_front, p.brake_bias_front.value_or(d.vehicle.brake_bias_front)}})
      if (std::abs(given - of_car) > 1e-9 * std::max(1.0, std::abs(of_car)))
        throw ApiError(400, key + ".vehicle." + field,
                       fmt::format("is {:g} but the car's vehicle.{} is {:g}: the car's values are the vehicle file's", given, field, of_car));
    (axle == Axle::Front ? car.front : car.rear) = std::move(d);
  }
  const std::shared_ptr<const Analysed> front = complete(car.front, "front"), rear = complete(car.rear, "rear");
  AxleRide<double> f, r;
  for (const auto& [ride, design, kept, key] : {std::tuple{&f, &car.front, front.get(), "front"}, std::tuple{&r, &car.rear, rear.get(), "rear"}})
    if (const auto problem = axleRide(*design, kept->analysis, *ride)) throw ApiError(400, key, "has no " + problem->what + ": the car's rates need it");
  const VehicleValues<double> v = vehicleValues(contribution(f, car.front), contribution(r, car.rear), car.vehicle, car.units);
  ojson values = ojson::array();
  for (const VehicleValueInfo& i : kVehicleValueInfo)
    if (v.has(i.value) || (i.value != VehicleValue::AntiDive && i.value != VehicleValue::AntiSquat && i.value != VehicleValue::AntiLift))
      values.push_back({{"key", std::string(i.key)}, {"label", std::string(i.label)}, {"value", jsonNumber(v.get(i.value))},
                        {"unit", unitName(i.value, car.units)}, {"decimals", i.decimals}});
  return jsonReply({{"values", values}});
}

Reply Api::save(const std::string& body) const {
  if (session_.design_path.empty())
    throw ApiError(409, "", "the server was started without a design file: there is nothing to save to (download the design instead)");
  const Design design = readDesign(body, "");
  complete(design, "");  // a file that `analyze` would refuse is not saved over a good one
  // Only ever the file the server was started with, written whole through a temporary file.
  io::writeOutputs({{session_.design_path, io::designFileText(design)}}, {});
  return jsonReply({{"saved", std::filesystem::path(session_.design_path).filename().string()}});
}

}  // namespace slasim::serve

// One call that analyses a design: every motion it has (heave; steer with a steering block;
// roll), each with its ride-position gains, and the seed's cornering roll centre; and the
// summary values of kSummaryInfo.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "slasim/corner.hpp"
#include "slasim/design.hpp"
#include "slasim/statistics.hpp"
#include "slasim/sweep.hpp"

namespace slasim {

// A motion's sweep and the exact derivatives of its metrics at its ride position.
struct MotionResult {
  Sweep sweep;
  Metrics<double> gains;

  Motion motion() const { return sweep.motion; }
  bool complete() const { return sweep.complete() && !sweep.positions.empty(); }
  std::optional<double> statistic(Metric m, Statistic s, const std::optional<Window>& window = std::nullopt) const {
    return slasim::statistic(sweep, gains, m, s, window);
  }
};

struct AnalyzeOptions {
  double rack = 0.0;           // the rack displacement held in the heave sweep (the design's side)
  unsigned motions = kHeave | kSteer | kRoll;  // which motions to run (those the design has); heave always
};

struct Analysis {
  Corner<double> corner;
  // One result per motion analysed, in the registry's order (kMotionInfo): heave first, always;
  // the others that were asked for and that the design has (steer with a steering block).
  std::vector<MotionResult> motions;
  std::vector<CorneringRollCenter> cornering;

  const MotionResult& heave() const { return motions.front(); }
  // The result of a motion, or null when it was not analysed.
  const MotionResult* result(Motion m) const;
  const Metrics<double>& ride() const { return heave().sweep.ride().metrics; }
  std::optional<double> statistic(Motion motion, Metric m, Statistic s, const std::optional<Window>& window = std::nullopt) const;
  std::optional<double> statistic(Metric m, Statistic s, const std::optional<Window>& window = std::nullopt) const {
    return statistic(Motion::Heave, m, s, window);
  }
};

// One summary value of an analysis (a row of kSummaryInfo; a gain for each heave metric), with
// its words and unit for the design.
struct SummaryItem {
  std::string name;   // JSON key: "camber_gain", "roll_camber", ...
  std::string label;  // for people
  std::string unit;
  std::optional<double> value;  // empty: undefined (null)
  std::optional<Quantity> quantity = std::nullopt;  // where a customary unit may be printed beside (customaryUnit)
  Summary summary = Summary::Gain;  // its row of kSummaryInfo
  Metric metric = Metric::Camber;   // the metric it is of (a gain's)
  std::string short_label = {};     // the console's

  const SummaryInfo& info() const { return slasim::info(summary); }
};

// Every summary value of an analysis, in the order of kSummaryInfo: each row whose motion was
// analysed (with positions) and that applies to the design, a gain for each heave metric that does.
std::vector<SummaryItem> summaryItems(const Design& design, const Analysis& analysis);
// The same values without their words: each item's JSON key and value (what the JSON writers
// need, at a fraction of the cost). The keys view summaryKey's static storage, so that no key is
// copied per analysis.
std::vector<std::pair<std::string_view, std::optional<double>>> summaryValues(const Design& design, const Analysis& analysis);

// The JSON key and the labels of a summary row for a metric ("{metric}" in them replaced). The
// key is made once for the program's life (a reference to it stays valid).
const std::string& summaryKey(Summary s, Metric m);
std::string summaryLabel(Summary s, Metric m);
std::string summaryShortLabel(Summary s, Metric m);
// The unit kind of a summary row's value for a metric: its row's, else its metric's where the
// statistic has the metric's unit; empty for a value per unit of the motion (a gain).
std::optional<Quantity> summaryQuantity(Summary s, Metric m);
// Its unit in a design unit: "deg/in", "%", "lbf·in/deg".
std::string summaryUnit(Summary s, Metric m, Units units);

// The parameters of the design's motions (vehicle, the rack of the heave sweep).
MotionParams motionParams(const Design& design, double rack = 0.0);

// The rack of the left corner model for a rack displacement of the design's own corner: a
// right-hand corner at rack r is the left corner at rack -r.
double modelRack(const Design& design, double rack);

// A motion's sweep of the design's corner (its registry row's sweep; heave at `rack`, the
// design's side); empty and incomplete when the design does not have the motion.
Sweep sweepOf(Motion motion, const Corner<double>& corner, const Design& design, double rack = 0.0);

// The values of the motion variable at which a complete sweep of the motion has positions (its
// registry row's range); none when the design does not have the motion.
std::vector<double> motionValues(Motion motion, const Design& design);

// The design's hard points must have passed checkGeometry(). Each motion's sweep may be
// incomplete (it binds): see MotionResult::complete().
Analysis analyze(const Design& design, const AnalyzeOptions& options = {});

}  // namespace slasim

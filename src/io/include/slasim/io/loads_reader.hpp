// The design file's `loads` and `tubes` blocks (docs/loads.md), read into a Design and written
// back; and a loads file (`slasim loads --loads FILE`) that replaces them. Errors are
// InputErrors naming the file and the field ("loads[2].force", "tubes.tie_rod.wall").
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "slasim/analysis.hpp"
#include "slasim/design.hpp"
#include "slasim/loads_analysis.hpp"
#include "slasim/targets.hpp"

namespace slasim::io {

class Field;  // json_reader.hpp

// Reads `loads` (an array of cases) into d.loads, in the slasim frame of the left corner. The
// design's frame, side, spring linkage and vehicle (brakes, drive) must be read already: a corner
// without a spring has no equilibrium under a load, and a fore-aft force that the axle cannot
// react (braking with brakes none, traction with drive none) is refused.
void readLoads(const Field& loads, Design& d);
// Reads `tubes` (a default and each member's own) into d.tubes; a member the design does not
// have as a two-force member (the spring; a leg of the arm that carries the rod) is refused.
void readTubes(const Field& tubes, Design& d);

// A loads file: {"loads": [...], "tubes": {...}}. Its cases replace the design's, and its tubes
// (when it has them) the design's; errors name `path`.
void readLoadsFile(const std::string& path, Design& d);
// The same from a loads file's content; errors name `label` as the file.
void parseLoadsFile(const std::string& text, const std::string& label, Design& d);

// The design's load cases at every position of its heave sweep (`analysis`, complete), or an
// InputError of `file` naming the case and position where the equilibrium fails
// ("loads[1]: \"cornering\" at +1.200 in of jounce: the knuckle's equilibrium is singular ...").
LoadsAnalysis loadsOf(const std::string& file, const Design& design, const Analysis& analysis);

// Whether member m carries an axial force in the design's equilibrium (the legs of the arm that
// carries the rod do not; the rod needs a rocker linkage, the drop link a bar).
bool carriesAxialForce(const Design& d, Member m);

// A target on the loads (targets files, --metrics lists): the design's case named `case_name`,
// `metric` (NAME_force, or NAME_buckling_safety_factor of a member with a tube) and `statistic`
// (static, slope, max_abs_change, min, max, max_abs; a buckling factor static, min or max). On a
// problem, `why` names the part at fault ("case", "metric" or "statistic") and says what is wrong.
struct LoadTargetProblem {
  std::string part;
  std::string message;
};
std::optional<LoadTarget> loadTargetOf(const Design& d, const std::string& case_name, const std::string& metric,
                                       const std::string& statistic, Statistic& statistic_out, LoadTargetProblem& why);

// The blocks as a design file has them, in the design's frame and side (null when empty).
nlohmann::ordered_json loadsToJson(const Design& d);
nlohmann::ordered_json tubesToJson(const Design& d);

// The fore-aft axis of the design's frame in words, for messages: "z (slasim)", "x (iso8855)".
std::string foreAftAxis(const Design& d);

}  // namespace slasim::io

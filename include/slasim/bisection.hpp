// Bisection between a solved state and a value that cannot be solved: written once.
#pragma once

#include <utility>

namespace slasim {

// Where a motion binds, between a solved state `good` and the value `bad` at which it could not
// be solved: bisection, each midpoint solved from the last state that was (so that the rack and
// roll solves start near their answer). `solveAt(from, value, out)` solves the motion at `value`
// from the solved state `from` into `out` and says whether it could (a failure's reason is the
// caller's to keep); `valueOf(state)` is the motion's value at a solved state; the search stops
// once `near(good's value, bad)` or after `iterations` halvings. Returns the last solved state.
// (The one bisection of slasim: a motion's binding along the rack or the roll, the spring's
// over-centre angle, and the travel solver's assembly limit and travel extreme.)
// `last_bad`, when given, receives the value the search ended on that could not be solved.
template <typename State, typename ValueOf, typename SolveAt, typename Near>
State locateBinding(State good, double bad, int iterations, ValueOf valueOf, SolveAt solveAt, Near near,
                    double* last_bad = nullptr) {
  for (int i = 0; i < iterations && !near(valueOf(good), bad); ++i) {
    const double mid = 0.5 * (valueOf(good) + bad);
    State m;
    if (solveAt(good, mid, m)) good = std::move(m);
    else bad = mid;
  }
  if (last_bad) *last_bad = bad;
  return good;
}

}  // namespace slasim

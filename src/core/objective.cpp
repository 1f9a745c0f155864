// The double instantiation of the objective (objective.hpp), compiled once for every caller.
#include "slasim/objective.hpp"

namespace slasim {

template Feasibility evaluateTargets(const Problem&, const double*, TargetValues<double>&);

}  // namespace slasim

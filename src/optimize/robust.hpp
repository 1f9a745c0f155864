// Robust targets: their bounds tightened by the manufacturing spread during the search, and the
// Monte Carlo check of a result.
#pragma once

#include <vector>

#include "constraint_plan.hpp"
#include "slasim/optimize.hpp"

namespace slasim::optimizer {

// The standard normal quantile z with P(Z <= z) = q.
double normalQuantile(double q);

// Sets the shift of every plan entry of a robust target to z_q sigma at the design moved to x:
// sigma from the exact Jacobian of the entry's source with respect to every hard-point
// coordinate (the linear spread, as `slasim tolerance` reports it). False when the design
// cannot be evaluated there (the shifts are left as they were).
bool updateRobustShifts(const Problem& problem, const std::vector<double>& x, ConstraintPlan& plan);

// The Monte Carlo check of target j (robust) at the design moved to x.
RobustCheck monteCarloCheck(const Problem& problem, const std::vector<double>& x, int j, int samples, unsigned seed);


}  // namespace slasim::optimizer

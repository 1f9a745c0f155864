// Shared by the constraint plan's and the robust targets' tests: a one-variable problem on the
// parallelogram, and a matcher for one entry of a constraint plan.
#pragma once

#include <cmath>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "optimize/constraint_plan.hpp"
#include "test_support.hpp"

namespace slasim::test {

// The parallelogram with one variable (the contact patch's x, as in optimize_test) and `targets`.
inline Problem problemWith(std::vector<Target> targets) {
  Problem p;
  p.design = test::parallelogram();
  p.variables = {{HardPoint::ContactPatch, 0, 21.0, 23.0, "contact_patch.x", {}}};
  p.targets = std::move(targets);
  return p;
}

// Checks one entry's fields.
inline ::testing::AssertionResult isEntry(const optimizer::PlanEntry& e, int target, int position, bool relative, double sign, double bound,
                                   double scale, bool equality) {
  const bool ok = e.target == target && e.constraint == -1 && e.position == position && e.relative_to_ride == relative &&
                  e.sign == sign && std::abs(e.bound - bound) <= 1e-12 && std::abs(e.scale - scale) <= 1e-12 &&
                  e.equality == equality && e.shift == 0.0;
  if (ok) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "entry {target " << e.target << ", constraint " << e.constraint << ", position "
                                       << e.position << ", relative " << e.relative_to_ride << ", sign " << e.sign << ", bound "
                                       << e.bound << ", scale " << e.scale << ", equality " << e.equality << ", shift " << e.shift
                                       << "}, expected {" << target << ", -1, " << position << ", " << relative << ", " << sign
                                       << ", " << bound << ", " << scale << ", " << equality << ", 0}";
}

}  // namespace slasim::test

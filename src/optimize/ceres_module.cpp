// The Ceres module (ceres_module.hpp): the refine stage's least squares, Levenberg-Marquardt
// with dense QR, within the parameters' bounds.
#include "ceres_module.hpp"

#include <algorithm>
#include <string>

#include <ceres/ceres.h>

namespace {

class Cost : public ceres::CostFunction {
 public:
  explicit Cost(const SlasimLeastSquares& p) : p_(p) {
    set_num_residuals(p.residuals);
    mutable_parameter_block_sizes()->push_back(p.parameters);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    return p_.evaluate(p_.context, parameters[0], residuals, jacobians ? jacobians[0] : nullptr) != 0;
  }

 private:
  const SlasimLeastSquares& p_;
};

class StopCallback : public ceres::IterationCallback {
 public:
  explicit StopCallback(const SlasimLeastSquares& p) : p_(p) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return p_.stop && p_.stop(p_.context) ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

 private:
  const SlasimLeastSquares& p_;
};

void copy(const std::string& from, char* to, std::size_t size) {
  const std::size_t n = std::min(from.size(), size - 1);
  std::copy(from.begin(), from.begin() + n, to);
  to[n] = '\0';
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int slasim_solve_least_squares_v1(SlasimLeastSquares* p) {
  ceres::Problem problem;
  problem.AddResidualBlock(new Cost(*p), nullptr, p->x);
  for (int i = 0; i < p->parameters; ++i) {
    problem.SetParameterLowerBound(p->x, i, p->lower[i]);
    problem.SetParameterUpperBound(p->x, i, p->upper[i]);
  }
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;
  o.max_num_iterations = p->max_iterations;
  o.function_tolerance = p->tolerance;
  o.gradient_tolerance = p->tolerance;
  o.parameter_tolerance = p->tolerance;
  o.num_threads = 1;
  o.logging_type = ceres::SILENT;
  StopCallback stop(*p);
  o.callbacks.push_back(&stop);
  std::string invalid;
  if (!o.IsValid(&invalid)) {
    copy("INVALID_OPTIONS", p->termination, sizeof p->termination);
    copy(invalid, p->message, sizeof p->message);
    return 0;
  }
  ceres::Solver::Summary summary;
  ceres::Solve(o, &problem, &summary);
  p->evaluations = summary.num_residual_evaluations;
  copy(ceres::TerminationTypeToString(summary.termination_type), p->termination, sizeof p->termination);
  copy(summary.message, p->message, sizeof p->message);
  return 1;
}

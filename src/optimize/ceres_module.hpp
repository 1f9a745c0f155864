// The refine stage's bounded least squares, solved by Ceres in a module of its own
// (libslasim_ceres.so, src/optimize/ceres_module.cpp) that slasim loads when a refine stage
// first runs. Ceres' solver brings glog, SuiteSparse, LAPACK and OpenBLAS, whose loading and
// initialisation (OpenBLAS starts its threads) cost some 15 ms: loaded with the program they were
// most of `slasim analyze`'s time, which never solves a least-squares problem. The residuals and
// their exact Jacobian stay on this side (ResidualFunctor on Jets, search.cpp); the module only
// sees numbers, through this plain C interface.
#pragma once

extern "C" {

struct SlasimLeastSquares {
  // In.
  int parameters = 0;
  int residuals = 0;
  const double* lower = nullptr;  // bounds of the parameters
  const double* upper = nullptr;
  int max_iterations = 0;
  double tolerance = 0.0;  // Ceres' function, gradient and parameter tolerances
  // The residuals at x and, unless `jacobian` is null, their Jacobian (row-major, residuals x
  // parameters); 0 where the design cannot be evaluated.
  int (*evaluate)(void* context, const double* x, double* residuals, double* jacobian) = nullptr;
  int (*stop)(void* context) = nullptr;  // nonzero: end the solve (Ceres' USER_FAILURE)
  void* context = nullptr;
  // In: the start; out: the result.
  double* x = nullptr;
  // Out.
  int evaluations = 0;        // residual evaluations
  char termination[64] = {};  // Ceres' termination type, as TerminationTypeToString() names it
  char message[512] = {};
};

// The module's one entry point; its name carries the version of this struct.
using SlasimSolveLeastSquares = int (*)(SlasimLeastSquares*);
inline constexpr const char* kSlasimSolveLeastSquaresSymbol = "slasim_solve_least_squares_v1";
int slasim_solve_least_squares_v1(SlasimLeastSquares* problem);

}  // extern "C"

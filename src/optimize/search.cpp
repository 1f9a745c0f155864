#include "search.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <ceres/jet.h>
#include <fmt/format.h>
#include <nlopt.hpp>

#include "ceres_module.hpp"
#include "slasim/jet.hpp"

namespace slasim::optimizer {

namespace {

// Least-squares residuals of the plan plus a pull of strength `pull` toward `anchor`.
struct ResidualFunctor {
  const Problem* problem;
  const ConstraintPlan* plan;
  std::vector<double> anchor;
  double pull;
  template <typename T>
  bool operator()(T const* const* parameters, T* out) const {
    TargetValues<T> v;
    if (evaluateTargets(*problem, parameters[0], v) != Feasibility::Ok) return false;
    residualValues(*plan, v, out);
    const std::size_t m = plan->entries.size();
    for (std::size_t i = 0; i < anchor.size(); ++i) {
      const double half = problem->variables[i].halfRange();
      out[m + i] = (parameters[0][i] - constant<T>(anchor[i])) * constant<T>(pull / half);
    }
    return true;
  }
};

std::string nloptName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "NLOPT_SUCCESS";
    case nlopt::STOPVAL_REACHED: return "NLOPT_STOPVAL_REACHED";
    case nlopt::FTOL_REACHED: return "NLOPT_FTOL_REACHED";
    case nlopt::XTOL_REACHED: return "NLOPT_XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED: return "NLOPT_MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED: return "NLOPT_MAXTIME_REACHED";
    case nlopt::FAILURE: return "NLOPT_FAILURE";
    case nlopt::INVALID_ARGS: return "NLOPT_INVALID_ARGS";
    case nlopt::OUT_OF_MEMORY: return "NLOPT_OUT_OF_MEMORY";
    case nlopt::ROUNDOFF_LIMITED: return "NLOPT_ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP: return "NLOPT_FORCED_STOP";
    default: break;
  }
  return "NLOPT_UNKNOWN";
}

std::string nloptMessage(nlopt::result r, const nlopt::opt& opt) {
  switch (r) {
    case nlopt::SUCCESS: return "converged";
    case nlopt::STOPVAL_REACHED: return "reached the stopping value";
    case nlopt::FTOL_REACHED: return fmt::format("converged: the objective changed by less than {:g}", opt.get_ftol_abs());
    case nlopt::XTOL_REACHED: return fmt::format("converged: the variables changed by less than {:g} relative", opt.get_xtol_rel());
    case nlopt::MAXEVAL_REACHED: return fmt::format("used its budget of {} evaluations", opt.get_maxeval());
    case nlopt::MAXTIME_REACHED: return "used its time budget";
    case nlopt::ROUNDOFF_LIMITED: return "stopped: roundoff errors limit further progress";
    case nlopt::FORCED_STOP: return "stopped on request";
    case nlopt::INVALID_ARGS: return "stopped: invalid arguments (a step left the region where the design can be evaluated)";
    default: break;
  }
  return "stopped: the algorithm failed";
}

// Runs NLopt, mapping its exceptions back to result codes (its C++ API throws for the negative
// ones) so that every stage ends with a code and a message.
nlopt::result runNlopt(nlopt::opt& opt, std::vector<double>& x, double& f) {
  try {
    return opt.optimize(x, f);
  } catch (const nlopt::forced_stop&) {
    return nlopt::FORCED_STOP;
  } catch (const nlopt::roundoff_limited&) {
    return nlopt::ROUNDOFF_LIMITED;
  } catch (const std::invalid_argument&) {
    return nlopt::INVALID_ARGS;
  } catch (const std::bad_alloc&) {
    return nlopt::OUT_OF_MEMORY;
  } catch (const std::exception&) {
    return nlopt::FAILURE;
  }
}

// A functor's values at x (one parameter block of n values, m rows) and, unless `jacobian` is
// null, its exact Jacobian (row-major): passes of Jets over kStride parameters at a time, the values
// from the last pass. The same arithmetic as Ceres' DynamicAutoDiffCostFunction, without its
// library (ceres_module.hpp).
template <typename Functor>
bool jetEvaluate(const Functor& functor, int n, int m, const double* x, double* values, double* jacobian) {
  if (!jacobian) {
    const double* parameters[] = {x};
    return functor(parameters, values);
  }
  using J = ceres::Jet<double, kStride>;
  std::vector<J> in(n), out(m);
  for (int i = 0; i < n; ++i) in[i].a = x[i];
  const J* parameters[] = {in.data()};
  for (int first = 0; first < n; first += kStride) {
    const int count = std::min(kStride, n - first);
    for (int i = 0; i < n; ++i) in[i].v.setZero();
    for (int j = 0; j < count; ++j) in[first + j].v[j] = 1.0;
    if (!functor(parameters, out.data())) return false;
    for (int k = 0; k < m; ++k)
      for (int j = 0; j < count; ++j) jacobian[k * n + first + j] = out[k].v[j];
  }
  for (int k = 0; k < m; ++k) values[k] = out[k].a;
  return true;
}

// The Ceres module, loaded once, on first use: beside the running program, beside the shared
// object that holds this code (the Python module, whose program is the interpreter), where this
// build put it, and where `cmake --install` puts it (relative to the program, then the
// configured prefix).
struct CeresModule {
  SlasimSolveLeastSquares solve = nullptr;
  std::string error;
};

const CeresModule& ceresModule() {
  static const CeresModule module = [] {
    CeresModule m;
    std::vector<std::string> candidates;
    std::string self(4096, '\0');
    const ssize_t length = readlink("/proc/self/exe", self.data(), self.size() - 1);
    const std::string dir = length > 0 ? self.substr(0, self.rfind('/', static_cast<std::size_t>(length))) : ".";
    candidates.push_back(dir + "/" SLASIM_CERES_MODULE_NAME);
    Dl_info here{};
    if (dladdr(reinterpret_cast<void*>(&ceresModule), &here) != 0 && here.dli_fname) {
      const std::string object = here.dli_fname;
      const std::size_t slash = object.rfind('/');
      if (slash != std::string::npos) candidates.push_back(object.substr(0, slash) + "/" SLASIM_CERES_MODULE_NAME);
    }
    candidates.push_back(SLASIM_CERES_MODULE_BUILD_PATH);
    candidates.push_back(dir + "/../" SLASIM_CERES_MODULE_INSTALL_RELATIVE "/" SLASIM_CERES_MODULE_NAME);
    candidates.push_back(SLASIM_CERES_MODULE_INSTALL_DIR "/" SLASIM_CERES_MODULE_NAME);
    for (const std::string& path : candidates) {
      if (access(path.c_str(), R_OK) != 0) continue;
      void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        m.error = dlerror();
        continue;
      }
      m.solve = reinterpret_cast<SlasimSolveLeastSquares>(dlsym(handle, kSlasimSolveLeastSquaresSymbol));
      if (m.solve) return m;
      m.error = fmt::format("{} has no {}", path, kSlasimSolveLeastSquaresSymbol);
      dlclose(handle);
    }
    if (m.error.empty())
      m.error = fmt::format("{} is neither beside the program or its library, nor at {}, nor in {}", SLASIM_CERES_MODULE_NAME,
                            SLASIM_CERES_MODULE_BUILD_PATH, SLASIM_CERES_MODULE_INSTALL_DIR);
    return m;
  }();
  return module;
}

}  // namespace

Search::Search(const Problem& problem, const OptimizeOptions& options, const std::vector<int>& skip)
    : problem_(problem), options_(options), plan_(makePlan(problem, skip)), x0_(problem.start()),
      started_(std::chrono::steady_clock::now()), best_merit_(std::numeric_limits<double>::infinity()) {
  for (const Variable& v : problem.variables) {
    lower_.push_back(v.lower);
    upper_.push_back(v.upper);
  }
  setObjective({});
}

void Search::setObjective(const Objective& o) {
  objective_ = o;
  cache_valid_ = false;
}

double Search::seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count(); }

double Search::movement(const double* x) const {
  double s = 0.0;
  for (std::size_t i = 0; i < x0_.size(); ++i) {
    const double d = (x[i] - x0_[i]) / problem_.variables[i].halfRange();
    s += d * d;
  }
  return s;
}

bool Search::stopRequested() {
  if (measuring_) return false;  // a stage's own start and end merits are taken even after a stop
  if (!stopped_ && options_.should_stop && options_.should_stop()) stopped_ = true;
  return stopped_;
}

// The plan's rows at x (and the objective row, if any); false where the design cannot be
// evaluated. Optionally with the Jacobian (row-major).
bool Search::constraintsAt(const double* x, std::vector<double>& c, std::vector<double>* jacobian) {
  if (stopRequested()) throw nlopt::forced_stop();  // NLopt's callbacks end the stage with FORCED_STOP
  ++evaluations_;
  if (!measuring_) report("");
  c.assign(rows(), 0.0);
  if (c.empty()) {
    // No rows (every target left out, no constraints): only whether the design assembles.
    // Ceres refuses a cost function with no residuals.
    TargetValues<double> v;
    if (jacobian) jacobian->clear();
    return evaluateTargets(problem_, x, v) == Feasibility::Ok;
  }
  if (jacobian) jacobian->assign(c.size() * x0_.size(), 0.0);
  const ConstraintFunctor functor{&problem_, &plan_, &objective_};
  return jetEvaluate(functor, static_cast<int>(x0_.size()), rows(), x, c.data(), jacobian ? jacobian->data() : nullptr);
}

// Squared violation of the plan's rows (equalities squared, inequalities as hinges squared).
double Search::violation(const std::vector<double>& c) const {
  double v = 0.0;
  for (int i = 0; i < plan_.equalities; ++i) v += c[i] * c[i];
  for (int i = plan_.equalities; i < plan_.equalities + plan_.inequalities; ++i) v += c[i] > 0.0 ? c[i] * c[i] : 0.0;
  return v;
}

// Merit of the global stage: violation, plus a small movement term that steers the search
// toward small redesigns (and, in least-squares mode, the tie-break toward the start).
double Search::merit(const double* x) {
  std::vector<double> c;
  if (!constraintsAt(x, c, nullptr)) return 1e6;
  const double m = violation(c) + 1e-2 * movement(x);
  if (m < best_merit_) best_merit_ = m;
  return m;
}

// The merit at x without counting it as a search evaluation. Also after a stop was asked for:
// a stage cancelled after 951 evaluations still says where it got to.
double Search::meritAt(const std::vector<double>& x) {
  const int e = evaluations_;
  measuring_ = true;
  const double m = merit(x.data());
  measuring_ = false;
  evaluations_ = e;
  return m;
}

void Search::begin(const char* name, const std::vector<double>& from) {
  StageSummary s;
  s.stage = name;
  s.merit_start = meritAt(from);  // also the best merit so far, before the stage's first report
  report(name);
  s.evaluations = evaluations_;
  s.seconds = seconds();
  stages_.push_back(s);
}

void Search::end(const std::vector<double>& to, const std::string& termination, const std::string& message) {
  StageSummary& s = stages_.back();
  s.evaluations = evaluations_ - s.evaluations;
  s.seconds = seconds() - s.seconds;
  s.merit_end = meritAt(to);
  s.termination = termination;
  s.message = message;
}

void Search::report(const char* stage) {
  if (stage[0] != '\0') stage_ = stage;
  if (!options_.progress || evaluations_ % 250 != 0) return;
  options_.progress({stage_, evaluations_, best_merit_, seconds()});
}

std::vector<double> Search::global() {
  begin("global (NLopt GN_CRS2_LM)", x0_);
  nlopt::srand(options_.seed);
  nlopt::opt opt(nlopt::GN_CRS2_LM, static_cast<unsigned>(x0_.size()));
  opt.set_lower_bounds(lower_);
  opt.set_upper_bounds(upper_);
  opt.set_maxeval(options_.max_evaluations);
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>&, void* self) { return static_cast<Search*>(self)->merit(x.data()); },
      this);
  std::vector<double> x = x0_;
  double f = meritAt(x);
  std::vector<double> best = x;
  const double best_f = f;
  const nlopt::result r = runNlopt(opt, x, f);
  // NLopt leaves its best point in x, also when it gives up early.
  if (opt.last_optimum_value() < best_f) best = x;
  end(best, nloptName(r), nloptMessage(r, opt));
  return best;
}

std::vector<double> Search::smallestChange(const std::vector<double>& from) {
  begin(objective_.target >= 0 ? "local objective (NLopt LD_SLSQP)" : "local (NLopt LD_SLSQP)", from);
  const unsigned n = static_cast<unsigned>(x0_.size());
  nlopt::opt opt(nlopt::LD_SLSQP, n);
  opt.set_lower_bounds(lower_);
  opt.set_upper_bounds(upper_);
  opt.set_maxeval(400);
  opt.set_xtol_rel(1e-12);
  opt.set_ftol_abs(1e-14);
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>& grad, void* data) {
        Search& s = *static_cast<Search*>(data);
        if (s.objective_.target >= 0) {
          // The objective row of the shared evaluation (one per point for all callbacks).
          s.cachedConstraints(x.data(), static_cast<unsigned>(x.size()));
          const std::size_t row = s.plan_.equalities + s.plan_.inequalities;
          for (std::size_t i = 0; i < x.size() && !grad.empty(); ++i) grad[i] = s.cache_ok_ ? s.cache_j_[row * x.size() + i] : 0.0;
          return s.cache_ok_ ? s.cache_c_[row] : 1e6;
        }
        for (std::size_t i = 0; i < x.size() && !grad.empty(); ++i) {
          const double half = s.problem_.variables[i].halfRange();
          grad[i] = 2.0 * (x[i] - s.x0_[i]) / (half * half);
        }
        return s.movement(x.data());
      },
      this);
  // SLSQP needs no more equalities than variables: with more, the targets conflict anyway,
  // and each equality becomes the band |c| <= 1/2 (half its tolerance) instead.
  const int e = plan_.equalities, i = plan_.inequalities;
  Block equalities{this, 0, e > static_cast<int>(n)}, inequalities{this, e, false};
  if (e > 0 && !equalities.band) opt.add_equality_mconstraint(blockValues, &equalities, std::vector<double>(e, 1e-9));
  if (e > 0 && equalities.band) opt.add_inequality_mconstraint(blockValues, &equalities, std::vector<double>(2 * e, 1e-9));
  if (i > 0) opt.add_inequality_mconstraint(blockValues, &inequalities, std::vector<double>(i, 1e-9));
  std::vector<double> x = from;
  double f = 0.0;
  // SLSQP may stop early (roundoff, or a step into an unassemblable region): x holds its last point.
  const nlopt::result r = runNlopt(opt, x, f);
  end(x, nloptName(r), nloptMessage(r, opt));
  return x;
}

// Rows [offset, offset + m) of the plan's constraints for NLopt, or as a band: each row c as
// the pair c - 1/2 <= 0 and -c - 1/2 <= 0. All blocks share one evaluation per point.
void Search::blockValues(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const Block& b = *static_cast<Block*>(data);
  Search& s = *b.search;
  s.cachedConstraints(x, n);
  const unsigned sides = b.band ? 2 : 1;
  for (unsigned r = 0; r < m / sides; ++r) {
    const std::size_t row = b.offset + r;
    for (unsigned side = 0; side < sides; ++side) {
      const unsigned out = r * sides + side;
      const double sign = side == 0 ? 1.0 : -1.0;
      result[out] = s.cache_ok_ ? sign * s.cache_c_[row] - (b.band ? 0.5 : 0.0) : 1e3;
      if (grad)
        for (unsigned j = 0; j < n; ++j) grad[out * n + j] = s.cache_ok_ ? sign * s.cache_j_[row * n + j] : 0.0;
    }
  }
}

void Search::cachedConstraints(const double* x, unsigned n) {
  if (cache_valid_ && std::equal(x, x + n, cache_x_.begin())) return;
  cache_x_.assign(x, x + n);
  cache_ok_ = constraintsAt(x, cache_c_, &cache_j_);
  cache_valid_ = true;
  if (cache_ok_) {
    const double m = violation(cache_c_) + 1e-2 * movement(x);
    best_merit_ = std::min(best_merit_, m);
  }
}

std::vector<double> Search::refine(const std::vector<double>& from, double pull) {
  begin("refine (Ceres Levenberg-Marquardt)", from);
  const CeresModule& module = ceresModule();
  if (!module.solve) {
    end(from, "UNAVAILABLE", "the Ceres module could not be loaded: " + module.error);
    return from;
  }
  struct Context {
    ResidualFunctor functor;
    int n, m;
    const std::function<bool()>& stop;
  } context{{&problem_, &plan_, from, pull}, static_cast<int>(from.size()),
            static_cast<int>(plan_.entries.size() + from.size()), options_.should_stop};
  std::vector<double> x = from;
  SlasimLeastSquares p;
  p.parameters = context.n;
  p.residuals = context.m;
  p.lower = lower_.data();
  p.upper = upper_.data();
  p.max_iterations = 60;
  p.tolerance = 1e-14;
  p.evaluate = [](void* c, const double* at, double* residuals, double* jacobian) {
    const Context& k = *static_cast<const Context*>(c);
    return jetEvaluate(k.functor, k.n, k.m, at, residuals, jacobian) ? 1 : 0;
  };
  p.stop = [](void* c) {
    const Context& k = *static_cast<const Context*>(c);
    return k.stop && k.stop() ? 1 : 0;
  };
  p.context = &context;
  p.x = x.data();
  const bool solved = module.solve(&p) != 0;
  evaluations_ += p.evaluations;
  if (std::string(p.termination) == "USER_FAILURE") stopped_ = true;
  end(solved ? x : from, p.termination, p.message);
  return solved ? x : from;
}

}  // namespace slasim::optimizer

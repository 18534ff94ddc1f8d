#include "local_maximize.hpp"

#include "galata/core/format.hpp"

#include <cmath>
#include <new>
#include <nlopt.hpp>
#include <sstream>
#include <stdexcept>

#include "nlopt_status.hpp"

namespace galata::solver_nlopt {

namespace {

nlopt::algorithm Native(LocalAlgorithm a) {
  switch (a) {
    case LocalAlgorithm::kBobyqa:
      return nlopt::LN_BOBYQA;
    case LocalAlgorithm::kCobyla:
      return nlopt::LN_COBYLA;
    case LocalAlgorithm::kNelderMead:
      return nlopt::LN_NELDERMEAD;
    case LocalAlgorithm::kSubplex:
      return nlopt::LN_SBPLX;
  }
  return nlopt::LN_BOBYQA;
}

struct CallbackData {
  const Objective* objective = nullptr;
  nlopt::opt* opt = nullptr;
  LocalMaximizeResult* result = nullptr;
};

// NLopt's C-style callback. Nothing may propagate out of it.
double Callback(const std::vector<double>& x, std::vector<double>& /*grad*/, void* raw) {
  auto* data = static_cast<CallbackData*>(raw);
  LocalMaximizeResult& r = *data->result;
  try {
    const double v = (*data->objective)(x);
    ++r.evaluations;
    if (!std::isfinite(v)) {
      std::ostringstream os;
      os << "the objective returned " << v << " at x[0] = " << x[0];
      r.message = os.str();
      data->opt->force_stop();
      return -std::numeric_limits<double>::max();
    }
    if (v > r.value) {
      r.value = v;
      r.x = x;
    }
    return v;
  } catch (const std::exception& e) {
    r.message = std::string("the objective threw: ") + e.what();
  } catch (...) {
    r.message = "the objective threw a non-standard exception";
  }
  try {
    data->opt->force_stop();
  } catch (...) {
  }
  return -std::numeric_limits<double>::max();
}

void Require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("MaximizeLocally: " + what);
}

}  // namespace

LocalMaximizeResult MaximizeLocally(const Objective& objective, const std::vector<double>& start,
                                    const std::vector<double>& lower,
                                    const std::vector<double>& upper,
                                    const LocalSearchOptions& options) {
  const std::size_t n = start.size();
  Require(n > 0, "the start point is empty");
  Require(lower.size() == n && upper.size() == n,
          "start has " + std::to_string(n) + " entries, lower " + std::to_string(lower.size()) +
              ", upper " + std::to_string(upper.size()));
  for (std::size_t i = 0; i < n; ++i) {
    Require(std::isfinite(start[i]) && std::isfinite(lower[i]) && std::isfinite(upper[i]),
            "entry " + std::to_string(i) + " of the start or the bounds is not finite");
    Require(lower[i] <= start[i] && start[i] <= upper[i],
            "start[" + std::to_string(i) + "] = " + std::to_string(start[i]) + " is outside [" +
                FormatNumber(lower[i]) + ", " + FormatNumber(upper[i]) + "]");
  }
  Require(static_cast<bool>(objective), "the objective is empty");
  options.Validate(n);

  LocalMaximizeResult result;
  result.method = std::string("NLopt ") + ToString(options.algorithm);
  result.x = start;
  nlopt::opt opt(Native(options.algorithm), static_cast<unsigned>(n));
  CallbackData data{&objective, &opt, &result};
  int native = NLOPT_FAILURE;
  std::vector<double> x = start;
  try {
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_max_objective(Callback, &data);
    if (options.x_relative_tolerance > 0.0) opt.set_xtol_rel(options.x_relative_tolerance);
    if (options.f_relative_tolerance > 0.0) opt.set_ftol_rel(options.f_relative_tolerance);
    opt.set_maxeval(options.max_evaluations);
    if (!options.initial_step.empty()) opt.set_initial_step(options.initial_step);
    double value = 0.0;
    native = static_cast<int>(opt.optimize(x, value));
  } catch (const nlopt::roundoff_limited&) {
    native = NLOPT_ROUNDOFF_LIMITED;  // the point reached is still usable: it is in result.x
  } catch (const nlopt::forced_stop&) {
    native = NLOPT_FORCED_STOP;
  } catch (const std::invalid_argument& e) {
    native = NLOPT_INVALID_ARGS;
    result.message = e.what();
  } catch (const std::bad_alloc&) {
    native = NLOPT_OUT_OF_MEMORY;
  } catch (const std::runtime_error& e) {
    native = NLOPT_FAILURE;
    if (result.message.empty()) result.message = e.what();
  }
  result.native_status = NloptStatusName(native);
  result.status = MapNloptStatus(native);
  return result;
}

}  // namespace galata::solver_nlopt

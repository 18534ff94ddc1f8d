#include "galata/core/newton.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <Eigen/QR>
#include <Eigen/SVD>

namespace galata {

const char* ToString(NewtonStatus status) {
  switch (status) {
    case NewtonStatus::kNotRun: return "not run";
    case NewtonStatus::kConverged: return "converged";
    case NewtonStatus::kMaxIterations: return "maximum iterations reached";
    case NewtonStatus::kLineSearchFailed: return "line search failed";
    case NewtonStatus::kSingularJacobian: return "singular Jacobian";
    case NewtonStatus::kEvaluationFailed: return "evaluation failed";
  }
  return "unknown";
}

Outcome ToOutcome(NewtonStatus status) {
  switch (status) {
    case NewtonStatus::kNotRun: return Outcome::kNotRun;
    case NewtonStatus::kConverged: return Outcome::kOk;
    case NewtonStatus::kMaxIterations: return Outcome::kNotConverged;
    case NewtonStatus::kLineSearchFailed: return Outcome::kStalled;
    case NewtonStatus::kSingularJacobian: return Outcome::kNumericalFailure;
    case NewtonStatus::kEvaluationFailed: return Outcome::kNumericalFailure;
  }
  return Outcome::kNotRun;
}

void NewtonOptions::Validate(int n) const {
  auto bad = [](const std::string& what) { throw std::invalid_argument("NewtonOptions: " + what); };
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) bad("tolerance must be positive");
  if (max_iterations < 1) bad("max_iterations must be at least 1");
  if (!(armijo > 0.0 && armijo < 0.5)) bad("armijo must lie in (0, 0.5)");
  if (!(backtrack > 0.0 && backtrack < 1.0)) bad("backtrack must lie in (0, 1)");
  if (!(min_step > 0.0 && min_step < 1.0)) bad("min_step must lie in (0, 1)");
  if ((lower.size() != 0 && lower.size() != n) || (upper.size() != 0 && upper.size() != n))
    bad("bounds must have one entry per variable");
  if (lower.size() && upper.size() && !(lower.array() <= upper.array()).all())
    bad("every lower bound must not exceed its upper bound");
}

NewtonResult SolveNewton(const VectorFunction& f, const Eigen::VectorXd& x0,
                         const NewtonOptions& options, const JacobianFunction& jacobian) {
  const int n = static_cast<int>(x0.size());
  options.Validate(n);
  NewtonResult r;
  r.tolerance = options.tolerance;
  r.residual_measure = "max |F_i|";
  r.method = jacobian ? "newton, Armijo backtracking, the caller's Jacobian"
                      : "newton, Armijo backtracking, central-difference Jacobian";
  Eigen::VectorXd x = x0;
  if (options.lower.size()) x = x.cwiseMax(options.lower);
  if (options.upper.size()) x = x.cwiseMin(options.upper);
  r.last_iterate = x;

  Eigen::VectorXd fx;
  auto evaluate = [&](const Eigen::VectorXd& at, Eigen::VectorXd& out) {
    ++r.evaluations;
    return f(at, out) && out.size() == n && out.allFinite();
  };
  if (!evaluate(x, fx)) {
    r.status = NewtonStatus::kEvaluationFailed;
    r.message = "the residual cannot be evaluated at the starting point (or is not square)";
    return r;
  }
  const JacobianFunction jac = jacobian ? jacobian
                                        : JacobianFunction([&f](const Eigen::VectorXd& at,
                                                                Eigen::MatrixXd& j) {
                                            CentralDifferenceOptions o;
                                            o.richardson = false;
                                            o.relative_step = 6e-6;  // ~ eps^(1/3)
                                            NumericalJacobian nj = CentralDifferenceJacobian(f, at, o);
                                            j = nj.jacobian;
                                            return nj.ok;
                                          });

  Eigen::MatrixXd jx;
  auto condition_of = [](const Eigen::MatrixXd& m) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
    const auto& s = svd.singularValues();
    return s(s.size() - 1) > 0.0 ? s(0) / s(s.size() - 1) : std::numeric_limits<double>::infinity();
  };

  r.residual = fx.lpNorm<Eigen::Infinity>();
  r.residual_history.push_back(r.residual);
  for (;;) {
    if (r.residual <= options.tolerance) {
      r.status = NewtonStatus::kConverged;
      r.root = x;
      r.last_iterate = x;
      ++r.jacobian_evaluations;
      if (jac(x, jx)) r.jacobian_condition = condition_of(jx);
      std::ostringstream os;
      os << "max |F| = " << r.residual << " <= tolerance " << options.tolerance;
      r.message = os.str();
      return r;
    }
    if (r.iterations >= options.max_iterations) {
      r.status = NewtonStatus::kMaxIterations;
      r.message = "no root within " + std::to_string(options.max_iterations) + " iterations";
      break;
    }
    ++r.jacobian_evaluations;
    if (!jac(x, jx) || jx.rows() != n || jx.cols() != n || !jx.allFinite()) {
      r.status = NewtonStatus::kEvaluationFailed;
      r.message = "the Jacobian cannot be evaluated";
      break;
    }
    r.jacobian_condition = condition_of(jx);
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(jx);
    if (qr.rank() < n || !(r.jacobian_condition < 1.0 / std::numeric_limits<double>::epsilon())) {
      r.status = NewtonStatus::kSingularJacobian;
      std::ostringstream os;
      os << "the Jacobian is singular to working precision (condition " << r.jacobian_condition
         << ") at a point where max |F| = " << r.residual;
      r.message = os.str();
      break;
    }
    const Eigen::VectorXd step = qr.solve(-fx);
    // Backtracking on phi(t) = 1/2 |F(x + t step)|^2; phi'(0) = -|F|^2 for the Newton step.
    const double phi0 = 0.5 * fx.squaredNorm();
    double t = 1.0;
    bool accepted = false;
    Eigen::VectorXd x_trial, f_trial;
    while (t >= options.min_step) {
      x_trial = x + t * step;
      if (options.lower.size()) x_trial = x_trial.cwiseMax(options.lower);
      if (options.upper.size()) x_trial = x_trial.cwiseMin(options.upper);
      if (evaluate(x_trial, f_trial) &&
          0.5 * f_trial.squaredNorm() <= (1.0 - 2.0 * options.armijo * t) * phi0) {
        accepted = true;
        break;
      }
      t *= options.backtrack;
    }
    ++r.iterations;
    if (!accepted) {
      r.status = NewtonStatus::kLineSearchFailed;
      std::ostringstream os;
      os << "no sufficient decrease along the Newton direction at max |F| = " << r.residual
         << ": the iterate is at or near a minimum of |F| that is not a root";
      r.message = os.str();
      break;
    }
    x = x_trial;
    fx = f_trial;
    r.last_iterate = x;
    r.residual = fx.lpNorm<Eigen::Infinity>();
    r.residual_history.push_back(r.residual);
  }
  r.last_iterate = x;
  return r;
}

}  // namespace galata

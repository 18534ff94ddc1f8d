#include "riccati_engine.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "diagnosis.hpp"
#include "galata/riccati/residual.hpp"
#include "input_checks.hpp"
#include "lapack.hpp"
#include "matrix_equation.hpp"
#include "scaling.hpp"
#include "subspace.hpp"

namespace galata::riccati::detail {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

RiccatiResidual Evaluate(Equation equation, const Coefficients& c, const Eigen::MatrixXd& X,
                         ResidualPrecision precision) {
  const Eigen::MatrixXd none;
  const Eigen::MatrixXd& S = c.has_s ? c.S : none;
  const Eigen::MatrixXd& E = c.has_e ? c.E : none;
  return equation == Equation::kCare ? CareResidual(c.A, c.B, c.Q, c.R, S, E, X, precision)
                                     : DareResidual(c.A, c.B, c.Q, c.R, S, E, X, precision);
}

// X M^-1 for symmetric M: Cholesky if positive definite, else LU; false if singular.
bool SolveSymmetric(const Eigen::MatrixXd& M, const Eigen::MatrixXd& rhs, Eigen::MatrixXd& out,
                    double singular_rcond) {
  Eigen::LLT<Eigen::MatrixXd> llt(M);
  if (llt.info() == Eigen::Success) {
    out = llt.solve(rhs);
    return out.allFinite();
  }
  if (!(ReciprocalCondition(M) >= singular_rcond)) return false;
  out = Eigen::PartialPivLU<Eigen::MatrixXd>(M).solve(rhs);
  return out.allFinite();
}

// The feedback gain K for the solution X: CARE R^-1 (B'XE + S'); DARE (R + B'XB)^-1 (B'XA + S').
bool Gain(Equation equation, const Coefficients& c, const Eigen::MatrixXd& X, double singular_rcond,
          Eigen::MatrixXd& K) {
  if (equation == Equation::kCare) {
    const Eigen::MatrixXd F = (c.has_e ? Eigen::MatrixXd(c.E.transpose() * X) : X) * c.B + c.S;
    return SolveSymmetric(c.R, F.transpose(), K, singular_rcond);
  }
  const Eigen::MatrixXd XB = X * c.B;
  const Eigen::MatrixXd F = c.A.transpose() * XB + c.S;
  Eigen::MatrixXd M = c.R + c.B.transpose() * XB;
  M = 0.5 * (M + M.transpose()).eval();
  return SolveSymmetric(M, F.transpose(), K, singular_rcond);
}

// Exact line search along a Newton direction of the CARE (Benner & Byers 1998): with
// Res(X + t D) = (1 - t) Res - t^2 V, minimise ||.||_F^2 over t in [0, 2].
double CareLineSearch(const Eigen::MatrixXd& residual, const Eigen::MatrixXd& V) {
  const double a = residual.squaredNorm(), b = (residual.array() * V.array()).sum(),
               g = V.squaredNorm();
  auto f = [&](double t) {
    return a * (1 - t) * (1 - t) - 2 * b * (1 - t) * t * t + g * t * t * t * t;
  };
  double best_t = 1.0, best_f = f(1.0);
  for (int k = 0; k <= 200; ++k) {
    const double t = 0.01 * k;
    if (f(t) < best_f) {
      best_f = f(t);
      best_t = t;
    }
  }
  for (int it = 0; it < 20; ++it) {  // Newton on f'(t) from the best grid point
    const double t = best_t;
    const double d1 = -2 * a * (1 - t) - 2 * b * (2 * t - 3 * t * t) + 4 * g * t * t * t;
    const double d2 = 2 * a - 2 * b * (2 - 6 * t) + 12 * g * t * t;
    if (!(d2 > 0.0)) break;
    const double next = std::min(2.0, std::max(0.0, t - d1 / d2));
    if (f(next) < best_f) {
      best_f = f(next);
      best_t = next;
    } else {
      break;
    }
  }
  return best_t > 0.0 ? best_t : 1.0;
}

// One Kleinman (CARE) or Hewer (DARE) step in scaled coordinates: the closed-loop Lyapunov or
// Stein equation for the correction, from a fresh Schur/QZ form of A - BK.
bool NewtonStep(Equation equation, const Coefficients& s, const Eigen::MatrixXd& X,
                const Eigen::MatrixXd& residual, double singular_rcond, Eigen::MatrixXd& delta) {
  Eigen::MatrixXd K;
  if (!Gain(equation, s, X, singular_rcond, K)) return false;
  const Eigen::MatrixXd Ac = s.A - s.B * K;
  MatrixEquationSolution sol = SolveMatrixEquation(equation == Equation::kDare, Ac,
                                                   s.has_e ? &s.E : nullptr, -residual);
  if (!sol.decomposed || sol.perturbed || !sol.Y.allFinite()) return false;
  delta = 0.5 * (sol.Y + sol.Y.transpose());
  if (equation == Equation::kCare) {
    Eigen::LLT<Eigen::MatrixXd> llt(s.R);
    if (llt.info() == Eigen::Success) {
      const Eigen::MatrixXd DE = s.has_e ? Eigen::MatrixXd(delta * s.E) : delta;
      const Eigen::MatrixXd W = llt.matrixL().solve(s.B.transpose() * DE);
      delta *= CareLineSearch(residual, W.transpose() * W);
    }
  }
  return true;
}

// Hager-Higham estimate of the 1-norm of the linear operator F (with adjoint Fa) on n x n
// matrices (Higham, ACM TOMS 14, 1988; LAPACK DLACN2), cut to three applications: F of the
// uniform matrix, Fa of its sign pattern, and F of the unit matrix that promises most. Both
// inputs of F are rank one, so F is given as F_outer(u, v) = F(u v').
template <typename Outer, typename Adj>
double EstimateOneNorm(Eigen::Index n, const Outer& F_outer, const Adj& Fa) {
  const double N = static_cast<double>(n * n);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  const Eigen::MatrixXd y = F_outer(ones, ones / N);
  double estimate = y.cwiseAbs().sum();
  if (n == 1) return estimate;
  const Eigen::MatrixXd xi = y.unaryExpr([](double v) { return v >= 0.0 ? 1.0 : -1.0; });
  const Eigen::MatrixXd z = Fa(xi);
  Eigen::Index r = 0, col = 0;
  const double zmax = z.cwiseAbs().maxCoeff(&r, &col);
  if (zmax <= z.sum() / N) return estimate;  // no unit matrix can do better (DLACN2's test)
  return std::max(estimate, F_outer(Eigen::VectorXd::Unit(n, r), Eigen::VectorXd::Unit(n, col))
                               .cwiseAbs()
                               .sum());
}

// Below this many states the DARE's reversed pencil QZ, which needs no reordering, is faster
// than the Cayley route's Schur form plus reordering (measured on dense problems: 0.9x its
// time at n = 20..50, 1.05x at n = 60).
constexpr Eigen::Index kDareCayleyMinStates = 55;
// From this many states on, the automatic route is the structure-preserving doubling when it
// applies (E = I, R well conditioned positive definite, Q - S R^-1 S' semidefinite): its
// iteration takes 1/4.5 to 1/2.5 of the direct routes' subspace step at n = 20..100 (level-3
// products and one LU a step, 5 to 14 steps). Below, every route costs well under a millisecond and the direct routes,
// which classify each eigenvalue against its perturbation radius, stay.
constexpr Eigen::Index kDoublingMinStates = 20;
// ... and up to this many: a step costs about 15 n^3 flops against the direct routes' ~200 n^3
// once, so a doubling that needs many steps loses at scale (CAREX 4.4, n = 421: 27 steps and
// 4.0 s against the Hamiltonian Schur form's 2.8 s). Up to 200 the measured cases need 5 to
// 14 steps (DAREX 4.1 at n = 200: 9).
constexpr Eigen::Index kDoublingMaxStates = 200;
// The doubling squares the closed loop's spectral radius rho at every step: 30 steps resolve
// 1 - rho down to about 1e-8; closer to the unit circle the QZ route decides.
constexpr int kMaxDoublingSteps = 30;
// A doubling's answer is accepted at or below this normalized residual (the issue's target
// for every collection example); kAuto then runs the direct route instead.
constexpr double kDoublingAcceptedResidual = 1e-13;

constexpr double kExtendedRcond = 1e-3;
constexpr double kExtendedStagnation = 1e-13;
// Long-double residuals cost about a third of a dense n = 100 DARE solve; they are spent where
// the double-precision answer's forward-error bound exceeds this (a condition of 1e3 at the
// double floor of ~1e-16 is not such a case).
constexpr double kExtendedForwardBound = 1e-12;

// The floor of the residual in double precision: perturbing X by half a unit in the last
// place of each entry, in a fixed +-1 pattern, changes the residual by Omega(D) to first
// order (Omega the closed-loop Lyapunov or Stein operator). No double-precision X can be
// expected to do better; refinement stops there.
double RepresentabilityFloor(Equation equation, const Coefficients& c, const Eigen::MatrixXd& X,
                             const Eigen::MatrixXd& K, double terms_norm) {
  if (!(terms_norm > 0.0)) return 0.0;
  const Eigen::Index n = X.rows();
  Eigen::MatrixXd D(n, n);
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j; i < n; ++i) {
      const unsigned long h = static_cast<unsigned long>((i + 1) * (j + 1)) * 2654435761UL;
      const double sign = ((h >> 7) & 1UL) ? 1.0 : -1.0;
      D(i, j) = D(j, i) = sign * 0.5 * kEps * std::abs(X(i, j));
    }
  const Eigen::MatrixXd Ac = c.A - c.B * K;
  Eigen::MatrixXd change;
  if (equation == Equation::kCare) {
    const Eigen::MatrixXd T = Ac.transpose() * (c.has_e ? Eigen::MatrixXd(D * c.E) : D);
    change = T + T.transpose();
  } else {
    change = Ac.transpose() * D * Ac -
             (c.has_e ? Eigen::MatrixXd(c.E.transpose() * D * c.E) : D);
  }
  return change.norm() / terms_norm;
}

// Reciprocal condition (1-norm estimate) of the matrix the quadratic term inverts.
double InvertedMatrixRcond(Equation equation, const Coefficients& c, const Eigen::MatrixXd& X) {
  Eigen::MatrixXd M = c.R;
  if (equation == Equation::kDare) M += c.B.transpose() * X * c.B;
  M = 0.5 * (M + M.transpose()).eval();
  return ReciprocalCondition(M);
}

std::string Fixed(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}

// One complete attempt with one route: subspace step, refinement, verification. The caller
// diagnoses failures and decides on a fallback.
struct Attempt {
  RiccatiResult result;
  bool subspace_failed = false;  // failed before a candidate X existed
};

Attempt Run(Equation equation, const Coefficients& c, const Scaling& scaling,
            const Coefficients& s, RiccatiMethod method, const RiccatiOptions& options) {
  Attempt attempt;
  RiccatiResult& result = attempt.result;
  result.residual_tolerance = options.residual_tolerance;
  result.method_used = method;
  const bool care = equation == Equation::kCare;
  const Eigen::Index n = c.A.rows();
  SubspaceResult sub =
      method == RiccatiMethod::kHamiltonianSchur
          ? HamiltonianSubspace(s, options.boundary_factor, options.singular_rcond)
      : method == RiccatiMethod::kDoubling
          ? DoublingSubspace(equation, s, options.pencil_rcond_threshold, kMaxDoublingSteps)
          : PencilSubspace(equation, s, options.boundary_factor, options.singular_rcond,
                           method == RiccatiMethod::kCayleySchur);
  result.subspace_rcond = sub.rcond;
  result.doubling_steps = sub.doubling_steps;
  result.method = method == RiccatiMethod::kHamiltonianSchur
                      ? "Hamiltonian Schur (DGEES + DTRSEN)"
                  : method == RiccatiMethod::kCayleySchur
                      ? "Cayley-transformed compressed pencil Schur (DGEES + DTRSEN)"
                  : method == RiccatiMethod::kDoubling
                      ? std::string(care ? "Cayley-transformed " : "") +
                            "structure-preserving doubling (" +
                            std::to_string(sub.doubling_steps) + " steps" +
                            (care ? ", gamma " + Fixed(sub.cayley_shift) : std::string()) +
                            ") + closed-loop Schur form"
                      : "compressed extended pencil QZ (DGGES + DTGSEN)";
  result.method += options.scale ? ", scaled" : ", unscaled";
  if (sub.status != RiccatiStatus::kSolved) {
    result.status = sub.status;
    result.message = sub.message;
    attempt.subspace_failed = true;
    return attempt;
  }

  // Refinement in scaled coordinates, judged by the residual in the caller's coordinates:
  // chord steps on the subspace's closed loop first, Newton steps (a fresh Schur form each)
  // when those stall, and residuals in long double when double precision is the limit.
  struct Iterate {
    Eigen::MatrixXd Xs, X;
    RiccatiResidual residual;
  };
  Iterate best{sub.X, scaling.SolutionToOriginal(sub.X), {}};
  // Evaluated in double, the quadratic term carries an error of about eps cond(M), M = R
  // (CARE) or R + B'XB (DARE), which can hide the true residual (CAREX 2.2): below
  // kExtendedRcond the residuals are evaluated in long double from the start.
  ResidualPrecision precision = ResidualPrecision::kDouble;
  if (options.extended_precision == ExtendedPrecision::kAlways ||
      (options.extended_precision == ExtendedPrecision::kAuto &&
       InvertedMatrixRcond(equation, c, best.X) < kExtendedRcond))
    precision = ResidualPrecision::kExtended;
  best.residual = Evaluate(equation, c, best.X, precision);
  result.residual_history.push_back(best.residual.normalized);
  {
    Eigen::MatrixXd K0;
    if (Gain(equation, c, best.X, options.singular_rcond, K0))
      result.residual_floor_estimate =
          RepresentabilityFloor(equation, c, best.X, K0, best.residual.terms_norm);
  }
  // Below the evaluation noise a step is driven by rounding, and an ill-conditioned closed
  // loop would amplify it into the solution (CAREX 2.4 at epsilon = 1e-8 loses its
  // stabilising property that way): refinement stops at the noise level or the floor.
  auto stop_level = [&] {
    const double noise = precision == ResidualPrecision::kDouble
                             ? options.refinement_target
                             : std::ldexp(options.refinement_target, -11);
    return std::isfinite(result.residual_floor_estimate)
               ? std::max(noise, result.residual_floor_estimate)
               : noise;
  };
  // The operator part of the condition estimate depends only on the subspace's factorization;
  // it is needed before refinement to decide on long-double residuals.
  double inverse_norm = std::numeric_limits<double>::quiet_NaN();
  if (options.estimate_condition && sub.chord.available) {
    // In the caller's coordinates Omega^-1(C) = D^-1 Omega~^-1(D C D) D^-1.
    // D (u v') D = (D u)(D v)'.
    auto F_outer = [&](const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
      return scaling.FromScaledCongruence(
          sub.chord.SolveOuter(scaling.d.cwiseProduct(u), scaling.d.cwiseProduct(v)));
    };
    auto Fa = [&](const Eigen::MatrixXd& W) {
      return scaling.ToScaledCongruence(sub.chord.SolveAdjoint(scaling.FromScaledCongruence(W)));
    };
    inverse_norm = EstimateOneNorm(n, F_outer, Fa);
  }
  auto condition = [&](const Iterate& it) {
    return it.X.norm() > 0.0 ? it.residual.terms_norm * inverse_norm / it.X.norm()
                             : std::numeric_limits<double>::quiet_NaN();
  };
  // Whether double precision is the limit: stagnation above 1e-13, or an ill-conditioned
  // equation whose forward-error bound (condition x residual) is still above
  // kExtendedForwardBound and would shrink with the residual.
  auto want_extended = [&] {
    if (precision != ResidualPrecision::kDouble ||
        options.extended_precision != ExtendedPrecision::kAuto)
      return false;
    const double kappa = condition(best);
    return best.residual.normalized > kExtendedStagnation ||
           (std::isfinite(kappa) && kappa * best.residual.normalized > kExtendedForwardBound);
  };
  int chord_steps = 0, newton_steps = 0;
  bool use_chord = sub.chord.available;
  const double newton_threshold = std::max(100.0 * options.refinement_target, 1e-13);
  while (options.refine && chord_steps + newton_steps < options.max_refinement_iterations &&
         best.residual.residual.size() != 0) {
    if (best.residual.normalized <= stop_level()) {
      if (want_extended()) {
        precision = ResidualPrecision::kExtended;
        best.residual = Evaluate(equation, c, best.X, precision);
        result.residual_history.push_back(best.residual.normalized);
        use_chord = sub.chord.available;
        continue;
      }
      break;
    }
    const Eigen::MatrixXd Rs = scaling.ResidualToScaled(best.residual.residual);
    Eigen::MatrixXd delta;
    bool ok = true;
    if (use_chord) {
      delta = sub.chord.Solve(-Rs);
      delta = 0.5 * (delta + delta.transpose()).eval();
      ok = delta.allFinite();
    } else {
      ok = NewtonStep(equation, s, best.Xs, Rs, options.singular_rcond, delta);
    }
    bool improved = false, stagnating = true;
    if (ok) {
      (use_chord ? chord_steps : newton_steps) += 1;
      Iterate next{best.Xs + delta, {}, {}};
      next.X = scaling.SolutionToOriginal(next.Xs);
      next.residual = Evaluate(equation, c, next.X, precision);
      if (!use_chord && !(next.residual.normalized < best.residual.normalized)) {
        for (double t : {0.5, 0.25}) {  // backtrack a Newton step that did not reduce
          Iterate part{best.Xs + t * delta, {}, {}};
          part.X = scaling.SolutionToOriginal(part.Xs);
          part.residual = Evaluate(equation, c, part.X, precision);
          if (part.residual.normalized < best.residual.normalized) {
            next = part;
            break;
          }
        }
      }
      // A chord step must halve the residual to count: a smaller gain is rounding noise.
      improved = use_chord ? next.residual.normalized <= 0.5 * best.residual.normalized
                           : next.residual.normalized < best.residual.normalized;
      stagnating = !improved || next.residual.normalized > 0.5 * best.residual.normalized;
      if (improved) {
        result.last_relative_correction =
            (next.X - best.X).norm() / std::max(next.X.norm(), std::numeric_limits<double>::min());
        best = next;
        result.residual_history.push_back(best.residual.normalized);
      }
    }
    if (!stagnating) continue;
    if (want_extended()) {
      precision = ResidualPrecision::kExtended;  // double precision is the limit: go past it
      best.residual = Evaluate(equation, c, best.X, precision);
      result.residual_history.push_back(best.residual.normalized);
      use_chord = sub.chord.available;
      continue;
    }
    if (use_chord && best.residual.normalized > newton_threshold) {
      use_chord = false;
      continue;
    }
    break;
  }
  result.refinement_iterations = chord_steps + newton_steps;
  result.newton_steps = newton_steps;
  result.method += "; refinement: " + std::to_string(chord_steps) + " chord + " +
                   std::to_string(newton_steps) + (care ? " Kleinman" : " Hewer") + " steps";
  if (precision == ResidualPrecision::kExtended) result.method += " with long-double residuals";

  // Verification in the caller's coordinates: residual, gain, closed-loop eigenvalues.
  const Eigen::MatrixXd X = 0.5 * (best.X + best.X.transpose());
  result.unverified_candidate = X;
  result.normalized_residual = best.residual.normalized;
  result.residual_precision = precision;
  result.normalized_residual_double =
      precision == ResidualPrecision::kDouble
          ? best.residual.normalized
          : Evaluate(equation, c, X, ResidualPrecision::kDouble).normalized;
  Eigen::MatrixXd K;
  if (!Gain(equation, c, X, options.singular_rcond, K)) {
    result.status = care ? RiccatiStatus::kNumericalFailure : RiccatiStatus::kSingularR;
    result.message = care ? "the gain R^-1 (B'XE + S') could not be formed"
                          : "R + B'XB is singular at the candidate solution";
    return attempt;
  }
  result.residual_floor_estimate =
      RepresentabilityFloor(equation, c, X, K, best.residual.terms_norm);
  const Eigen::MatrixXd Ac = c.A - c.B * K;
  int info = 0;
  result.closed_loop_eigenvalues =
      c.has_e ? GeneralizedEigenvalues(Ac, c.E, info) : Eigenvalues(Ac, info);
  if (info != 0 || !result.closed_loop_eigenvalues.allFinite()) {
    result.status = RiccatiStatus::kNumericalFailure;
    result.message = "the closed-loop eigenvalues could not be computed";
    return attempt;
  }
  result.stability_margin = care ? -result.closed_loop_eigenvalues.real().maxCoeff()
                                 : 1.0 - result.closed_loop_eigenvalues.cwiseAbs().maxCoeff();
  if (!(result.stability_margin > 0.0)) {
    result.status = RiccatiStatus::kNoStabilisingSolution;
    result.message = std::string("the closed loop of the computed X is not stable: ") +
                     (care ? "max Re(lambda) = " : "max |lambda| = ") +
                     Fixed(care ? -result.stability_margin : 1.0 - result.stability_margin);
    return attempt;
  }
  result.condition_estimate = condition(best);
  if (!(result.normalized_residual <= options.residual_tolerance)) {
    result.status = RiccatiStatus::kResidualTooLarge;
    result.message = "normalized residual " + Fixed(result.normalized_residual) +
                     " exceeds the tolerance " + Fixed(options.residual_tolerance);
    return attempt;
  }
  result.status = RiccatiStatus::kSolved;
  result.solution = X;
  result.gain = K;
  result.message = "stabilising solution verified: normalized residual " +
                   Fixed(result.normalized_residual) + " (" + ToString(precision) +
                   "), stability margin " + Fixed(result.stability_margin);
  return attempt;
}

}  // namespace

Coefficients CheckCoefficients(const char* function, const Eigen::MatrixXd& A,
                               const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                               const Eigen::MatrixXd& R, const Eigen::MatrixXd& S,
                               const Eigen::MatrixXd& E) {
  RequireSquare(function, "A", A);
  const Eigen::Index n = A.rows(), m = B.cols();
  if (n == 0) throw std::invalid_argument(std::string(function) + ": A is empty (0 states)");
  RequireSize(function, "B", B, n, m);
  if (m == 0)
    throw std::invalid_argument(std::string(function) + ": B (" + SizeText(B) +
                                ") has no columns; with no input the equation is a Lyapunov "
                                "or Stein equation (SolveLyapunov, SolveStein)");
  RequireSize(function, "Q", Q, n, n);
  RequireSize(function, "R", R, m, m);
  Coefficients c;
  c.A = A;
  c.B = B;
  c.has_s = S.size() != 0;
  c.has_e = E.size() != 0;
  if (c.has_s) RequireSize(function, "S", S, n, m);
  if (c.has_e) RequireSize(function, "E", E, n, n);
  c.S = c.has_s ? S : Eigen::MatrixXd::Zero(n, m);
  c.E = c.has_e ? E : Eigen::MatrixXd::Identity(n, n);
  const char* names[] = {"A", "B", "Q", "R", "S", "E"};
  const Eigen::MatrixXd* ms[] = {&A, &B, &Q, &R, &c.S, &c.E};
  for (int i = 0; i < 6; ++i) RequireFinite(function, names[i], *ms[i]);
  RequireSymmetric(function, "Q", Q);
  RequireSymmetric(function, "R", R);
  c.Q = 0.5 * (Q + Q.transpose());
  c.R = 0.5 * (R + R.transpose());
  return c;
}

RiccatiResult SolveRiccati(const char* function, Equation equation, const Coefficients& c,
                           const RiccatiOptions& options) {
  options.Validate();
  const auto start = std::chrono::steady_clock::now();
  auto finish = [&](RiccatiResult r) {
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  RiccatiResult early;
  early.residual_tolerance = options.residual_tolerance;
  const bool care = equation == Equation::kCare;
  const Eigen::Index n = c.A.rows();

  // Preconditions that are outcomes, not input errors.
  if (c.has_e) {
    const double e_rcond = ReciprocalCondition(c.E);
    if (!(e_rcond >= options.singular_rcond)) {
      early.status = RiccatiStatus::kSingularE;
      early.message = "E is singular (rcond " + Fixed(e_rcond) +
                      "): the descriptor equation needs a regular E";
      return finish(early);
    }
  }
  double r_rcond = 1.0;
  {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(c.R, Eigen::EigenvaluesOnly);
    const Eigen::VectorXd& ev = eig.eigenvalues();  // ascending
    const double lo = ev(0), big = std::max(std::abs(ev(0)), std::abs(ev(ev.size() - 1)));
    r_rcond = big > 0.0 ? lo / big : 0.0;
    if (care && big > 0.0 && lo < -options.singular_rcond * big) {
      early.status = RiccatiStatus::kIndefiniteR;
      early.message = "R must be positive definite for the CARE; its smallest eigenvalue is " +
                      Fixed(lo) + " (largest magnitude " + Fixed(big) + ")";
      return finish(early);
    }
    if (care && !(r_rcond > options.singular_rcond)) {
      early.status = RiccatiStatus::kSingularR;
      early.message = "R is singular (smallest/largest eigenvalue " + Fixed(r_rcond) +
                      "): the CARE needs R^-1";
      return finish(early);
    }
  }

  RiccatiMethod method = options.method;
  if (method == RiccatiMethod::kHamiltonianSchur && (!care || c.has_e))
    throw std::invalid_argument(std::string(function) +
                                ": RiccatiMethod::kHamiltonianSchur needs a CARE with E = I; use "
                                "kExtendedPencil or kAuto");
  if (method == RiccatiMethod::kCayleySchur && care)
    throw std::invalid_argument(std::string(function) +
                                ": RiccatiMethod::kCayleySchur is for the DARE; use "
                                "kHamiltonianSchur, kExtendedPencil or kAuto");
  if (method == RiccatiMethod::kDoubling && c.has_e)
    throw std::invalid_argument(std::string(function) +
                                ": RiccatiMethod::kDoubling needs E = I; use kExtendedPencil or "
                                "kAuto");
  const bool automatic = method == RiccatiMethod::kAuto;
  const Scaling scaling = options.scale ? ComputeScaling(c) : IdentityScaling(n, c.B.cols());
  const Coefficients s = scaling.Apply(c);
  // The doubling is the fastest from kDoublingMinStates to kDoublingMaxStates states; else
  // the Schur routes, except for the DARE below kDareCayleyMinStates states, where the
  // reversed pencil QZ is. Their answers are verified like any other, and a failed one is
  // replaced below. (The CARE's QZ route would have to reorder as much as its Hamiltonian
  // Schur form, and is slower at every size.)
  if (automatic) {
    if (n >= kDoublingMinStates && n <= kDoublingMaxStates &&
        DoublingApplies(s, options.pencil_rcond_threshold, nullptr))
      method = RiccatiMethod::kDoubling;
    else if (care)
      method = (!c.has_e && r_rcond >= options.pencil_rcond_threshold) ? RiccatiMethod::kHamiltonianSchur
                                                                       : RiccatiMethod::kExtendedPencil;
    else
      method = (!c.has_e && n >= kDareCayleyMinStates) ? RiccatiMethod::kCayleySchur
                                                      : RiccatiMethod::kExtendedPencil;
  }

  Attempt attempt = Run(equation, c, scaling, s, method, options);
  auto fall_back = [&](RiccatiMethod next) {
    const std::string first = attempt.result.method + ": " + attempt.result.message;
    const RiccatiMethod from =
        attempt.result.fallback_used ? attempt.result.fallback_from : attempt.result.method_used;
    attempt = Run(equation, c, scaling, s, next, options);
    attempt.result.method += " (after " + first + ")";
    attempt.result.fallback_used = true;
    attempt.result.fallback_from = from;
  };
  // A doubling's answer is kept only at the accuracy the direct routes reach: on
  // ill-conditioned problems its X can stay above that even after refinement (the chain of
  // 21 integrators, CAREX 4.1: 6e-11). A failed or less accurate doubling of the CARE hands
  // over to the Hamiltonian Schur form (its direct route when E = I and R is positive
  // definite, the doubling's domain), of the DARE to the pencil QZ below.
  if (method == RiccatiMethod::kDoubling && attempt.result.solved() &&
      attempt.result.normalized_residual > kDoublingAcceptedResidual) {
    attempt.result.status = RiccatiStatus::kResidualTooLarge;
    attempt.result.message = "normalized residual " + Fixed(attempt.result.normalized_residual) +
                             " above the direct routes' " + Fixed(kDoublingAcceptedResidual);
    attempt.result.solution.reset();
    attempt.result.gain.reset();
  }
  if (automatic && care && method == RiccatiMethod::kDoubling && !attempt.result.solved())
    fall_back(RiccatiMethod::kHamiltonianSchur);
  // A faster route whose answer fails verification is not the last word: QZ of the pencil is
  // the robust route. An eigenvalue on the axis found by the Hamiltonian Schur form is (its
  // QR step is backward stable for H itself).
  const bool hamiltonian_boundary =
      attempt.result.method_used == RiccatiMethod::kHamiltonianSchur && attempt.subspace_failed &&
      attempt.result.status == RiccatiStatus::kEigenvaluesOnBoundary;
  if (automatic && attempt.result.method_used != RiccatiMethod::kExtendedPencil &&
      !attempt.result.solved() && !hamiltonian_boundary)
    fall_back(RiccatiMethod::kExtendedPencil);
  RiccatiResult result = attempt.result;
  if (result.status == RiccatiStatus::kEigenvaluesOnBoundary ||
      result.status == RiccatiStatus::kNoStabilisingSolution) {
    if (auto why = DiagnoseStructure(equation, c)) {
      result.status = why->status;
      result.message = why->message + "; " + result.message;
    }
  }
  return finish(result);
}

}  // namespace galata::riccati::detail

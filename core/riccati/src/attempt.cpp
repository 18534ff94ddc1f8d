#include "attempt.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "closed_loop.hpp"
#include "doubling.hpp"
#include "evidence.hpp"
#include "format.hpp"
#include "galata/lapack/lapack.hpp"
#include "power_of_two.hpp"
#include "subspace.hpp"

namespace galata::riccati::detail {

namespace {

constexpr double kExtendedRcond = 1e-3;
constexpr double kExtendedStagnation = 1e-13;
// Long-double residuals cost about a third of a dense n = 100 DARE solve; they are spent where
// the double-precision answer's forward-error bound exceeds this (a condition of 1e3 at the
// double floor of ~1e-16 is not such a case).
constexpr double kExtendedForwardBound = 1e-12;

std::string MethodName(RiccatiMethod method, bool care, const SubspaceResult& sub, bool scale) {
  std::string name =
      method == RiccatiMethod::kHamiltonianSchur ? "Hamiltonian Schur (DGEES + DTRSEN)"
      : method == RiccatiMethod::kCayleySchur
          ? "Cayley-transformed compressed pencil Schur (DGEES + DTRSEN)"
      : method == RiccatiMethod::kDoubling
          ? std::string(care ? "Cayley-transformed " : "") + "structure-preserving doubling (" +
                std::to_string(sub.doubling_steps) + " steps" +
                (care ? ", gamma " + Sig(sub.cayley_shift) : std::string()) +
                ") + closed-loop Schur form"
          : "compressed extended pencil QZ (DGGES + DTGSEN)";
  return name + (scale ? ", scaled" : ", unscaled");
}

// For a candidate from an ill-conditioned basis: the closed loop of the scaled candidate, its
// orthogonal Schur factorization as the chord factor (E = I), and whether it is stable. The
// Kleinman and Hewer iterations converge from a stabilising X (Kleinman, IEEE TAC 13, 1968;
// Hewer, IEEE TAC 16, 1971); from one that does not stabilise nothing is promised, so such a
// candidate ends the attempt after one n x n Schur form instead of a run of Newton steps.
bool StabilisingCandidate(Equation equation, const Coefficients& s, const Eigen::MatrixXd& Xs,
                          double singular_rcond, ChordFactor& chord, double& worst) {
  const bool discrete = equation == Equation::kDare;
  chord = ChordFactor{};
  worst = std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixXd K;
  if (!Gain(equation, s, Xs, singular_rcond, K)) return false;
  const Eigen::MatrixXd Ac = s.A - s.B * K;
  if (!s.has_e) {
    std::string why;
    if (!ClosedLoopChord(Ac, discrete, chord, worst, why)) return false;
  } else {
    // No orthogonal factorization of a descriptor closed loop: Newton steps only.
    int info = 0;
    const Eigen::VectorXcd ev = lapack::QzEigenvalues(Ac, s.E, info);
    if (info != 0 || !ev.allFinite()) return false;
    worst = discrete ? ev.cwiseAbs().maxCoeff() : ev.real().maxCoeff();
  }
  return discrete ? worst < 1.0 : worst < 0.0;
}

}  // namespace

Attempt RunRoute(Equation equation, const Coefficients& c, const Scaling& scaling,
                 const Coefficients& s, RiccatiMethod method, const RiccatiOptions& options) {
  Attempt attempt;
  RiccatiResult& result = attempt.result;
  result.tolerance = options.residual_tolerance;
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
  result.method = MethodName(method, care, sub, options.scale);
  if (sub.status != RiccatiStatus::kSolved) {
    result.status = sub.status;
    result.message = sub.message;
    attempt.subspace_failed = true;
    attempt.uncertified_split = sub.uncertified_split;
    return attempt;
  }

  // Refinement in scaled coordinates, judged by the residual in the caller's coordinates:
  // chord steps on the subspace's closed loop first, Newton steps (a fresh Schur form each)
  // when those stall, and residuals in long double when double precision is the limit.
  struct Iterate {
    Eigen::MatrixXd Xs, X;
    ScaledResidual residual;
    double normalized() const { return residual.value.normalized; }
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
  result.residual_history.push_back(best.normalized());

  attempt.ill_conditioned_basis = sub.ill_conditioned_basis;
  if (sub.ill_conditioned_basis) {
    double worst = 0.0;
    if (!StabilisingCandidate(equation, s, sub.X, options.singular_rcond, sub.chord, worst)) {
      // The CARE's time scaling divides the closed-loop eigenvalues by alpha.
      const double shown = care ? worst * scaling.alpha : worst;
      result.status = RiccatiStatus::kNotFoundToAccuracy;
      result.unverified_candidate = 0.5 * (best.X + best.X.transpose());
      result.residual = best.normalized();
      result.residual_precision = precision;
      result.method += "; refinement: not started";
      result.message =
          "not found to the required accuracy: the stable subspace's basis is ill conditioned "
          "(rcond(E U1) = " + Sig(sub.rcond) + ", below " + Sig(options.singular_rcond) +
          ") and its candidate X (||X||_F = " + Sig(SafeNorm(best.X)) +
          ") does not stabilise (" + (care ? "max Re(lambda) = " : "max |lambda| = ") +
          Sig(shown) + "); normalized residual " + Sig(best.normalized()) + ", tolerance " +
          Sig(options.residual_tolerance) +
          "; refinement is not promised to converge from it";
      return attempt;
    }
  }
  {
    Eigen::MatrixXd K0;
    if (Gain(equation, c, best.X, options.singular_rcond, K0))
      result.residual_floor_estimate =
          RepresentabilityFloor(equation, c, best.X, K0, best.residual);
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
  // The operator part of the condition estimate depends only on the chord factorization; it
  // is needed before refinement to decide on long-double residuals. In the caller's
  // coordinates Omega^-1(C) = D^-1 Omega~^-1(D C D) D^-1 / alpha, and D (u v') D = (D u)(D v)'.
  auto estimate_inverse_norm = [&](const ChordFactor& chord) {
    if (!options.estimate_condition || !chord.available)
      return std::numeric_limits<double>::quiet_NaN();
    auto F_outer = [&](const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
      return scaling.FromScaledCongruence(
          chord.SolveOuter(scaling.d.cwiseProduct(u), scaling.d.cwiseProduct(v)));
    };
    auto Fa = [&](const Eigen::MatrixXd& W) {
      return scaling.ToScaledCongruence(chord.SolveAdjoint(scaling.FromScaledCongruence(W)));
    };
    return std::ldexp(EstimateOneNorm(n, F_outer, Fa), -scaling.alpha_exponent);
  };
  double inverse_norm = estimate_inverse_norm(sub.chord);
  auto condition = [&](const Iterate& it) {
    return ConditionEstimate(it.residual, inverse_norm, it.X);
  };
  // Whether double precision is the limit: stagnation above 1e-13, or an ill-conditioned
  // equation whose forward-error bound (condition x residual) is still above
  // kExtendedForwardBound and would shrink with the residual.
  auto want_extended = [&] {
    if (precision != ResidualPrecision::kDouble ||
        options.extended_precision != ExtendedPrecision::kAuto)
      return false;
    const double kappa = condition(best);
    return best.normalized() > kExtendedStagnation ||
           (std::isfinite(kappa) && kappa * best.normalized() > kExtendedForwardBound);
  };
  int chord_steps = 0, newton_steps = 0;
  bool use_chord = sub.chord.available;
  const double newton_threshold = std::max(100.0 * options.refinement_target, 1e-13);
  while (options.refine && chord_steps + newton_steps < options.max_refinement_iterations &&
         best.residual.value.residual.size() != 0) {
    if (best.normalized() <= stop_level()) {
      if (want_extended()) {
        precision = ResidualPrecision::kExtended;
        best.residual = Evaluate(equation, c, best.X, precision);
        result.residual_history.push_back(best.normalized());
        use_chord = sub.chord.available;
        continue;
      }
      break;
    }
    const Eigen::MatrixXd Rs = scaling.ResidualToScaled(best.residual.value.residual, best.residual.exponent);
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
      if (!use_chord && !(next.normalized() < best.normalized())) {
        for (double t : {0.5, 0.25}) {  // backtrack a Newton step that did not reduce
          Iterate part{best.Xs + t * delta, {}, {}};
          part.X = scaling.SolutionToOriginal(part.Xs);
          part.residual = Evaluate(equation, c, part.X, precision);
          if (part.normalized() < best.normalized()) {
            next = part;
            break;
          }
        }
      }
      // A chord step must halve the residual to count: a smaller gain is rounding noise.
      improved = use_chord ? next.normalized() <= 0.5 * best.normalized()
                           : next.normalized() < best.normalized();
      stagnating = !improved || next.normalized() > 0.5 * best.normalized();
      if (improved) {
        result.last_relative_correction =
            SafeNorm(next.X - best.X) / std::max(SafeNorm(next.X), std::numeric_limits<double>::min());
        best = next;
        result.residual_history.push_back(best.normalized());
      }
    }
    if (!stagnating) continue;
    if (want_extended()) {
      precision = ResidualPrecision::kExtended;  // double precision is the limit: go past it
      best.residual = Evaluate(equation, c, best.X, precision);
      result.residual_history.push_back(best.normalized());
      use_chord = sub.chord.available;
      continue;
    }
    if (use_chord && best.normalized() > newton_threshold) {
      use_chord = false;
      continue;
    }
    break;
  }
  result.iterations = chord_steps + newton_steps;
  result.newton_steps = newton_steps;
  result.method += "; refinement: " + std::to_string(chord_steps) + " chord + " +
                   std::to_string(newton_steps) + (care ? " Kleinman" : " Hewer") + " steps";
  if (precision == ResidualPrecision::kExtended) result.method += " with long-double residuals";

  // Verification in the caller's coordinates: residual, gain, closed-loop eigenvalues.
  const Eigen::MatrixXd X = 0.5 * (best.X + best.X.transpose());
  result.unverified_candidate = X;
  result.residual = best.normalized();
  result.residual_precision = precision;
  result.normalized_residual_double =
      precision == ResidualPrecision::kDouble
          ? best.normalized()
          : Evaluate(equation, c, X, ResidualPrecision::kDouble).value.normalized;
  Eigen::MatrixXd K;
  if (!Gain(equation, c, X, options.singular_rcond, K)) {
    result.status = care ? RiccatiStatus::kNumericalFailure : RiccatiStatus::kSingularR;
    result.message = care ? "the gain R^-1 (B'XE + S') could not be formed"
                          : "R + B'XB is singular at the candidate solution";
    return attempt;
  }
  result.residual_floor_estimate =
      RepresentabilityFloor(equation, c, X, K, best.residual);
  const Eigen::MatrixXd Ac = ClosedLoop(equation, c, X, K);
  int info = 0;
  result.closed_loop_eigenvalues =
      c.has_e ? lapack::QzEigenvalues(Ac, c.E, info) : lapack::SchurEigenvalues(Ac, info);
  if (info != 0 || !result.closed_loop_eigenvalues.allFinite()) {
    result.status = RiccatiStatus::kNumericalFailure;
    result.message = "the closed-loop eigenvalues could not be computed";
    return attempt;
  }
  result.stability_margin = care ? -result.closed_loop_eigenvalues.real().maxCoeff()
                                 : 1.0 - result.closed_loop_eigenvalues.cwiseAbs().maxCoeff();
  if (!(result.stability_margin > 0.0)) {
    // A computed X that does not stabilise shows nothing about the stabilising one.
    result.status = RiccatiStatus::kNotFoundToAccuracy;
    result.message = std::string("not found to the required accuracy: the closed loop of the "
                                 "computed X is not stable (") +
                     (care ? "max Re(lambda) = " : "max |lambda| = ") +
                     Sig(care ? -result.stability_margin : 1.0 - result.stability_margin) +
                     "); normalized residual " + Sig(result.residual) +
                     ", tolerance " + Sig(options.residual_tolerance);
    return attempt;
  }
  // A Newton-refined candidate of an ill-conditioned basis gets its condition estimate from
  // its own closed loop's Schur form: the subspace's factorization goes through E U1.
  if (attempt.ill_conditioned_basis && newton_steps > 0 && !s.has_e) {
    ChordFactor chord;
    double worst = 0.0;
    if (StabilisingCandidate(equation, s, best.Xs, options.singular_rcond, chord, worst))
      inverse_norm = estimate_inverse_norm(chord);
  }
  result.condition_estimate = condition(best);
  if (!(result.residual <= options.residual_tolerance)) {
    result.status = RiccatiStatus::kResidualTooLarge;
    result.message = "not found to the required accuracy: the stabilising candidate's "
                     "normalized residual " + Sig(result.residual) +
                     " exceeds the tolerance " + Sig(options.residual_tolerance) +
                     " (condition estimate " + Sig(result.condition_estimate) +
                     ", stability margin " + Sig(result.stability_margin) +
                     ", floor of a double-precision X about " +
                     Sig(result.residual_floor_estimate) + ")";
    return attempt;
  }
  result.status = RiccatiStatus::kSolved;
  result.solution = X;
  result.gain = K;
  result.message = "stabilising solution verified: normalized residual " +
                   Sig(result.residual) + " (" + ToString(precision) +
                   "), stability margin " + Sig(result.stability_margin);
  return attempt;
}
}  // namespace galata::riccati::detail

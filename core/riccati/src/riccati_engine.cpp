#include "riccati_engine.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "attempt.hpp"
#include "diagnosis.hpp"
#include "doubling.hpp"
#include "format.hpp"
#include "input_checks.hpp"
#include "galata/lapack/lapack.hpp"
#include "scaling.hpp"

namespace galata::riccati::detail {

namespace {

// The automatic route's thresholds. The policy and the measurements behind each number are
// recorded once, in docs/adr/0003-riccati-routes.md.
// Below this many states the DARE's reversed pencil QZ, which needs no reordering, beats the
// Cayley route's Schur form plus reordering.
constexpr Eigen::Index kDareCayleyMinStates = 55;
// From this many states on, the automatic route is the structure-preserving doubling when it
// applies (E = I, R well conditioned positive definite, Q - S R^-1 S' semidefinite). Below,
// the direct routes, which classify each eigenvalue against its perturbation radius, stay.
constexpr Eigen::Index kDoublingMinStates = 20;
// ... and up to this many: a step costs about 15 n^3 flops against the direct routes' ~200 n^3
// once, so a doubling that needs many steps loses at scale.
constexpr Eigen::Index kDoublingMaxStates = 200;
// A doubling's answer is accepted at or below this normalized residual (the target
// for every collection example); above it, kAuto runs the direct route instead.
constexpr double kDoublingAcceptedResidual = 1e-13;

}  // namespace

RiccatiResult SolveRiccati(const char* function, Equation equation, const Coefficients& c,
                           const RiccatiOptions& options) {
  options.Validate();
  const auto start = std::chrono::steady_clock::now();
  auto finish = [&](RiccatiResult r) {
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.residual_measure = "||Res(X)||_F / sum of the Frobenius norms of the terms";
    if (r.method_used != RiccatiMethod::kAuto)
      r.routes.push_back({ToString(r.method_used), r.outcome(), std::string()});
    return r;
  };
  RiccatiResult early;
  early.tolerance = options.residual_tolerance;
  const bool care = equation == Equation::kCare;
  const Eigen::Index n = c.A.rows();

  // Preconditions that are outcomes, not input errors.
  if (c.has_e) {
    const double e_rcond = lapack::ReciprocalCondition(c.E);
    if (!(e_rcond >= options.singular_rcond)) {
      early.status = RiccatiStatus::kSingularE;
      early.message = "E is singular (rcond " + Sig(e_rcond) +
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
                      Sig(lo) + " (largest magnitude " + Sig(big) + ")";
      return finish(early);
    }
    if (care && !(r_rcond > options.singular_rcond)) {
      early.status = RiccatiStatus::kSingularR;
      early.message = "R is singular (smallest/largest eigenvalue " + Sig(r_rcond) +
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
  const Scaling scaling = options.scale ? ComputeScaling(equation, c) : IdentityScaling(n, c.B.cols());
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

  Attempt attempt = RunRoute(equation, c, scaling, s, method, options);
  std::vector<Route> routes;  // the routes left behind, in order
  auto fall_back = [&](RiccatiMethod next) {
    const std::string first = attempt.result.method + ": " + attempt.result.message;
    routes.push_back({ToString(attempt.result.method_used), attempt.result.outcome(),
                      attempt.result.message});
    attempt = RunRoute(equation, c, scaling, s, next, options);
    attempt.result.method += " (after " + first + ")";
  };
  // A doubling's answer is kept only at the accuracy the direct routes reach: on
  // ill-conditioned problems its X can stay above that even after refinement (CAREX 4.1 at
  // n = 21; ADR 0003). A failed or less accurate doubling of the CARE hands
  // over to the Hamiltonian Schur form (its direct route when E = I and R is positive
  // definite, the doubling's domain), of the DARE to the pencil QZ below.
  if (method == RiccatiMethod::kDoubling && attempt.result.ok() &&
      attempt.result.residual > kDoublingAcceptedResidual) {
    attempt.result.status = RiccatiStatus::kResidualTooLarge;
    attempt.result.message = "normalized residual " + Sig(attempt.result.residual) +
                             " above the direct routes' " + Sig(kDoublingAcceptedResidual);
    attempt.result.solution.reset();
    attempt.result.gain.reset();
  }
  if (automatic && care && method == RiccatiMethod::kDoubling && !attempt.result.ok())
    fall_back(RiccatiMethod::kHamiltonianSchur);
  // A faster route whose answer fails verification is not the last word: QZ of the pencil is
  // the robust route. It is not run after the Hamiltonian Schur form when that form decided
  // (an eigenvalue on the axis: its QR step is backward stable for H itself), when it could
  // not classify the spectrum (QZ of the same Hamiltonian pencil cannot either), or when its
  // basis U1 was ill conditioned: cond(U1) is about ||X~||, a property of the solution that
  // the pencil's basis of the same subspace shares, and its candidate has been refined or
  // refused on its own closed loop (issue 17: a 300-state refusal in the time of one 2n Schur
  // form instead of two factorizations; ADR 0003).
  const bool hamiltonian_final =
      attempt.result.method_used == RiccatiMethod::kHamiltonianSchur &&
      ((attempt.subspace_failed &&
        (attempt.result.status == RiccatiStatus::kEigenvaluesOnBoundary ||
         attempt.uncertified_split)) ||
       attempt.ill_conditioned_basis);
  if (automatic && attempt.result.method_used != RiccatiMethod::kExtendedPencil &&
      !attempt.result.ok() && !hamiltonian_final)
    fall_back(RiccatiMethod::kExtendedPencil);
  RiccatiResult result = attempt.result;
  result.routes = std::move(routes);
  // Why: a mode uncontrollable (unobservable) to within rounding names a certified status;
  // otherwise the least controllable mode beyond the boundary is part of the evidence.
  if (result.status == RiccatiStatus::kEigenvaluesOnBoundary ||
      result.status == RiccatiStatus::kNotFoundToAccuracy ||
      result.status == RiccatiStatus::kNoStabilisingSolution) {
    const Diagnosis why = DiagnoseStructure(equation, c, scaling, options.boundary_factor);
    if (why.certified()) {
      result.status = why.status;
      result.message = why.message + "; " + result.message;
    } else if (result.status == RiccatiStatus::kNotFoundToAccuracy && !why.message.empty()) {
      result.message += "; " + why.message;
    }
  }
  return finish(result);
}

}  // namespace galata::riccati::detail

#include "galata/riccati/lyapunov.hpp"

#include <cmath>
#include <string>

#include "input_checks.hpp"
#include "galata/lapack/lapack.hpp"
#include "matrix_equation.hpp"
#include "quasi_triangular.hpp"

namespace galata::riccati {

namespace {

enum class Kind { kContinuous, kDiscrete };

void CheckInputs(const char* function, const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                 const Eigen::MatrixXd* E, double tolerance) {
  detail::RequireSquare(function, "A", A);
  detail::RequireSize(function, "Q", Q, A.rows(), A.rows());
  if (E != nullptr) detail::RequireSize(function, "E", *E, A.rows(), A.rows());
  detail::RequireFinite(function, "A", A);
  detail::RequireFinite(function, "Q", Q);
  if (E != nullptr) detail::RequireFinite(function, "E", *E);
  detail::RequireSymmetric(function, "Q", Q);
  if (!(tolerance > 0.0) || !std::isfinite(tolerance))
    throw std::invalid_argument(std::string(function) +
                                ": residual_tolerance must be finite and positive");
}

// Continuous: A'XE + E'XA + Q; discrete: A'XA - E'XE + Q (E null: identity).
double NormalizedResidual(Kind kind, const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                          const Eigen::MatrixXd* E, const Eigen::MatrixXd& X) {
  Eigen::MatrixXd t1, t2;
  if (kind == Kind::kContinuous) {
    t1 = E != nullptr ? Eigen::MatrixXd(A.transpose() * X * (*E))
                      : Eigen::MatrixXd(A.transpose() * X);
    t2 = t1.transpose();
  } else {
    t1 = A.transpose() * X * A;
    t2 = E != nullptr ? Eigen::MatrixXd(-(E->transpose() * X * (*E))) : Eigen::MatrixXd(-X);
  }
  const double terms = t1.norm() + t2.norm() + Q.norm();
  const double res = (t1 + t2 + Q).norm();
  return terms > 0.0 ? res / terms : 0.0;
}

LyapunovResult Solve(Kind kind, const Eigen::MatrixXd& A, const Eigen::MatrixXd& Qin,
                     const Eigen::MatrixXd* E, double tolerance) {
  LyapunovResult result;
  result.tolerance = tolerance;
  const Eigen::MatrixXd Q = 0.5 * (Qin + Qin.transpose());
  if (A.rows() == 0) {
    result.status = LyapunovStatus::kSolved;
    result.solution = Eigen::MatrixXd(0, 0);
    result.residual = 0.0;
    result.message = "empty equation";
    return result;
  }
  detail::MatrixEquationSolution core =
      detail::SolveMatrixEquation(kind == Kind::kDiscrete, A, E, -Q);
  if (!core.decomposed) {
    result.status = LyapunovStatus::kNumericalFailure;
    result.message = core.message;
    return result;
  }
  Eigen::MatrixXd X = 0.5 * (core.Y + core.Y.transpose());
  result.unverified_candidate = X;
  if (!X.allFinite()) {
    result.status = LyapunovStatus::kNumericalFailure;
    result.message = "the computed solution has non-finite entries";
    return result;
  }
  result.residual = NormalizedResidual(kind, A, Q, E, X);
  if (core.perturbed) {
    result.status = LyapunovStatus::kSingular;
    result.message = kind == Kind::kContinuous
                         ? "the operator is singular: two eigenvalues of A (of (A, E)) add to zero"
                         : "the operator is singular: two eigenvalues of A (of (A, E)) have "
                           "product one";
    return result;
  }
  if (!(result.residual <= tolerance)) {
    result.status = LyapunovStatus::kResidualTooLarge;
    result.message = "normalized residual above the tolerance";
    return result;
  }
  result.status = LyapunovStatus::kSolved;
  result.solution = X;
  result.message = "solved";
  return result;
}

}  // namespace

LyapunovResult SolveLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                             double residual_tolerance) {
  CheckInputs("SolveLyapunov", A, Q, nullptr, residual_tolerance);
  return Solve(Kind::kContinuous, A, Q, nullptr, residual_tolerance);
}

LyapunovResult SolveLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                             const Eigen::MatrixXd& E, double residual_tolerance) {
  CheckInputs("SolveLyapunov", A, Q, &E, residual_tolerance);
  return Solve(Kind::kContinuous, A, Q, &E, residual_tolerance);
}

LyapunovResult SolveStein(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                          double residual_tolerance) {
  CheckInputs("SolveStein", A, Q, nullptr, residual_tolerance);
  return Solve(Kind::kDiscrete, A, Q, nullptr, residual_tolerance);
}

LyapunovResult SolveStein(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                          const Eigen::MatrixXd& E, double residual_tolerance) {
  CheckInputs("SolveStein", A, Q, &E, residual_tolerance);
  return Solve(Kind::kDiscrete, A, Q, &E, residual_tolerance);
}

namespace detail {

MatrixEquationSolution SolveMatrixEquation(bool discrete, const Eigen::MatrixXd& A,
                                           const Eigen::MatrixXd* E, const Eigen::MatrixXd& C) {
  MatrixEquationSolution out;
  Eigen::MatrixXd left, right;  // A = left S right', E = left T right'
  if (E == nullptr) {
    lapack::RealSchur schur = lapack::ComputeRealSchur(A, true);
    if (schur.info != 0) {
      out.message = "the real Schur decomposition (DGEES) failed, info " +
                    std::to_string(schur.info);
      return out;
    }
    out.Y = schur.U.transpose() * C * schur.U;
    const std::vector<int> blocks = lapack::DiagonalBlockStarts(schur.T);
    out.perturbed =
        (discrete ? SolveQuasiTriangular(&schur.T, &schur.T, nullptr, nullptr, -1.0, blocks, out.Y)
                  : SolveQuasiTriangular(&schur.T, nullptr, nullptr, &schur.T, 1.0, blocks, out.Y))
            .perturbed;
    out.Y = schur.U * out.Y * schur.U.transpose();
  } else {
    lapack::GeneralizedSchur qz = lapack::ComputeGeneralizedSchur(A, *E, true, true);
    if (qz.info != 0) {
      out.message = "the QZ decomposition (DGGES) failed, info " + std::to_string(qz.info);
      return out;
    }
    // A'YE = Z S' (Q'YQ) T Z': the equation for Q'YQ has right-hand side Z'CZ.
    out.Y = qz.Z.transpose() * C * qz.Z;
    const std::vector<int> blocks = lapack::DiagonalBlockStarts(qz.S);
    out.perturbed =
        (discrete ? SolveQuasiTriangular(&qz.S, &qz.S, &qz.T, &qz.T, -1.0, blocks, out.Y)
                  : SolveQuasiTriangular(&qz.S, &qz.T, &qz.T, &qz.S, 1.0, blocks, out.Y))
            .perturbed;
    out.Y = qz.Q * out.Y * qz.Q.transpose();
  }
  out.decomposed = true;
  return out;
}

}  // namespace detail

}  // namespace galata::riccati

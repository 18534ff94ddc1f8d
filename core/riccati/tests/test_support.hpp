#pragma once
// Independent references for the Riccati tests: dense Kronecker solves of the Lyapunov and
// Stein equations (a different algorithm from the Schur-based solvers under test), and the
// eigenvalues of A - BK.
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "galata/riccati/result.hpp"

namespace galata::riccati::testing {

// vec(A'XE + E'XA) = (E' kron A' + A' kron E') vec(X).
inline Eigen::MatrixXd KroneckerLyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                                         const Eigen::MatrixXd& E) {
  const Eigen::Index n = A.rows();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      K.block(i * n, j * n, n, n) += E(j, i) * A.transpose() + A(j, i) * E.transpose();
    }
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(Q.data(), n * n);
  const Eigen::VectorXd x = K.fullPivLu().solve(-q);
  return Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
}

// vec(A'XA - E'XE) = (A' kron A' - E' kron E') vec(X).
inline Eigen::MatrixXd KroneckerStein(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q,
                                      const Eigen::MatrixXd& E) {
  const Eigen::Index n = A.rows();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      K.block(i * n, j * n, n, n) += A(j, i) * A.transpose() - E(j, i) * E.transpose();
    }
  const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(Q.data(), n * n);
  const Eigen::VectorXd x = K.fullPivLu().solve(-q);
  return Eigen::Map<const Eigen::MatrixXd>(x.data(), n, n);
}

// The 1-norm of the inverse of the closed-loop operator on vec(D), exactly: Omega(D) =
// Ac'D + D Ac (continuous) or Ac'D Ac - D (discrete), as a Kronecker matrix, inverted
// densely; the largest column sum of |K^-1| (what Hager-Higham estimates from below).
inline double ClosedLoopInverseOneNorm(const Eigen::MatrixXd& Ac, bool discrete) {
  const Eigen::Index n = Ac.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd K(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      // Block (i, j) of kron(X, Y) is X(i, j) Y; vec(Ac'D) = kron(I, Ac') vec(D),
      // vec(D Ac) = kron(Ac', I) vec(D), vec(Ac'D Ac) = kron(Ac', Ac') vec(D).
      K.block(i * n, j * n, n, n) =
          discrete ? Eigen::MatrixXd(Ac(j, i) * Ac.transpose() - I(i, j) * I)
                   : Eigen::MatrixXd(I(i, j) * Ac.transpose() + Ac(j, i) * I);
    }
  return K.fullPivLu().inverse().cwiseAbs().colwise().sum().maxCoeff();
}

// condition_estimate = terms_norm ||Omega^-1||_1 / ||X||_F, and its estimate of ||Omega^-1||_1
// is a Hager-Higham lower bound: at most the exact norm of the Kronecker inverse at the
// closed loop Ac, and (on the well-conditioned plants of the tests) at least a third of it.
inline void ExpectInverseNormEstimateWithinAFactorOfThree(const RiccatiResult& r,
                                                          double terms_norm,
                                                          const Eigen::MatrixXd& Ac,
                                                          bool discrete) {
  const double estimate = r.condition_estimate * r.solution->norm() / terms_norm;
  const double exact = ClosedLoopInverseOneNorm(Ac, discrete);
  EXPECT_LE(estimate, exact * (1.0 + 1e-10));
  EXPECT_GE(estimate, exact / 3.0);
}

// Closed forms of the scalar equations, evaluated in long double (whose exponent range, to
// 1e4932, holds every intermediate of the extreme-scale tests: a^2 = 1e310 for a = 1e155).
// CARE 2aex - e^2 b^2 x^2 / r + q = 0 (e > 0): x = r (a + sqrt(a^2 + b^2 q / r)) / (e b^2),
// closed-loop pencil eigenvalue -sqrt(a^2 + b^2 q / r) / e.
// DARE a^2 x - e^2 x - a^2 b^2 x^2 / (r + b^2 x) + q = 0, that is e^2 b^2 x^2 - p x - q r = 0
// with p = (a^2 - e^2) r + q b^2: the positive root (the stabilising one for q, r > 0), taken
// without cancellation, and the eigenvalue a r / (e (r + b^2 x)).
struct ScalarClosedForm {
  long double x, pole;
};

inline ScalarClosedForm ScalarCare(long double a, long double b, long double q, long double r,
                                   long double e = 1.0L) {
  const long double root = std::sqrt(a * a + b * b * q / r);
  // For a < 0 the same root as q / (e (root - a)), without the cancellation in a + root.
  const long double x = a >= 0.0L ? r * (a + root) / (e * b * b) : q / (e * (root - a));
  return {x, -root / e};
}

inline ScalarClosedForm ScalarDare(long double a, long double b, long double q, long double r,
                                   long double e = 1.0L) {
  const long double p = (a * a - e * e) * r + q * b * b;
  const long double d = std::sqrt(p * p + 4.0L * e * e * b * b * q * r);
  const long double x = p >= 0.0L ? (p + d) / (2.0L * e * e * b * b) : 2.0L * q * r / (d - p);
  return {x, a * r / (e * (r + b * b * x))};
}

inline double MaxRealPart(const Eigen::MatrixXd& M) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues().real().maxCoeff();
}

inline double SpectralRadius(const Eigen::MatrixXd& M) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace galata::riccati::testing

#pragma once
// The closed loop of a candidate X: its gain, and the Newton (Kleinman/Hewer) correction.
#include <Eigen/Core>

#include "riccati_engine.hpp"

namespace galata::riccati::detail {

// X M^-1 for symmetric M: Cholesky if positive definite, else LU; false if singular.
bool SolveSymmetric(const Eigen::MatrixXd& M, const Eigen::MatrixXd& rhs, Eigen::MatrixXd& out,
                    double singular_rcond);

// The feedback gain K for the solution X: CARE R^-1 (B'XE + S'); DARE (R + B'XB)^-1 (B'XA + S').
bool Gain(Equation equation, const Coefficients& c, const Eigen::MatrixXd& X, double singular_rcond,
          Eigen::MatrixXd& K);

// The closed loop A - BK of the gain K at X. For the DARE with R positive definite the same
// matrix is (I + B R^-1 B'X)^-1 (A - B R^-1 S') (push-through identity), which avoids the
// cancellation of A - BK when BK nearly equals A (A = 1e100 has the closed-loop pole 1e-100,
// which A - BK rounds to 1e84); it is used where its first-order error is the smaller.
Eigen::MatrixXd ClosedLoop(Equation equation, const Coefficients& c, const Eigen::MatrixXd& X,
                           const Eigen::MatrixXd& K);

// One Kleinman (CARE) or Hewer (DARE) step in scaled coordinates: the closed-loop Lyapunov or
// Stein equation for the correction, from a fresh Schur/QZ form of A - BK, with the exact line
// search of Benner & Byers (IEEE TAC 43, 1998) for the CARE.
bool NewtonStep(Equation equation, const Coefficients& s, const Eigen::MatrixXd& X,
                const Eigen::MatrixXd& residual, double singular_rcond, Eigen::MatrixXd& delta);

}  // namespace galata::riccati::detail

#pragma once
// The cross term S eliminated through the Cholesky factor L of R (positive definite):
// A^ = A - B R^-1 S', G = B R^-1 B' = W'W with W = L^-1 B', Q^ = Q - S R^-1 S' (not
// symmetrized). Shared by the Hamiltonian matrix, the doubling's standard form and its
// domain test (same operations, same results).
#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "riccati_engine.hpp"

namespace galata::riccati::detail {

struct WithoutCrossTerm {
  Eigen::MatrixXd A, G, Q;
};

inline WithoutCrossTerm EliminateCrossTerm(const Coefficients& c,
                                           const Eigen::LLT<Eigen::MatrixXd>& llt) {
  const Eigen::MatrixXd Wt = llt.matrixL().solve(c.B.transpose());  // L^-1 B'
  WithoutCrossTerm out{c.A, Wt.transpose() * Wt, c.Q};
  if (c.has_s) {
    const Eigen::MatrixXd V = llt.matrixL().solve(c.S.transpose());  // L^-1 S'
    out.A -= Wt.transpose() * V;
    out.Q -= V.transpose() * V;
  }
  return out;
}

}  // namespace galata::riccati::detail

#include "chord_factor.hpp"

#include <algorithm>
#include <complex>
#include <limits>
#include <utility>

#include "galata/lapack/lapack.hpp"
#include "quasi_triangular.hpp"

namespace galata::riccati::detail {

namespace {

Eigen::MatrixXd Flip(const Eigen::MatrixXd& M) { return M.reverse(); }  // J M J

}  // namespace

Eigen::MatrixXd ChordFactor::Solve(const Eigen::MatrixXd& C) const {
  Eigen::MatrixXd Y = U1.transpose() * C * U1;
  if (cayley) {
    const Eigen::MatrixXd IT = Eigen::MatrixXd::Identity(Lambda.rows(), Lambda.cols()) - Lambda;
    Y = 0.5 * (IT.transpose() * Y * IT);
  }
  return SolveTransformed(std::move(Y));
}

Eigen::MatrixXd ChordFactor::SolveOuter(const Eigen::VectorXd& u, const Eigen::VectorXd& v) const {
  // U1'(u v')U1 = (U1'u)(U1'v)', and the Cayley congruence keeps it rank one: two matrix-vector
  // products where Solve spends four matrix products.
  Eigen::VectorXd a = U1.transpose() * u, b = U1.transpose() * v;
  if (cayley) {
    a -= Lambda.transpose() * a.eval();
    b -= Lambda.transpose() * b.eval();
    a *= 0.5;
  }
  return SolveTransformed(a * b.transpose());
}

Eigen::MatrixXd ChordFactor::SolveTransformed(Eigen::MatrixXd Y) const {
  if (discrete) SolveQuasiTriangular(&Lambda, &Lambda, nullptr, nullptr, -1.0, blocks, Y);
  else SolveQuasiTriangular(&Lambda, nullptr, nullptr, &Lambda, 1.0, blocks, Y);
  return FromTransformed(Y);  // D = P^-T Y P^-1 with P = E U1
}

Eigen::MatrixXd ChordFactor::FromTransformed(const Eigen::MatrixXd& Y) const {
  if (orthogonal) return U1 * Y * U1.transpose();
  const Eigen::MatrixXd Z = lu_pt.solve(Y);
  return lu_pt.solve(Z.transpose()).transpose();
}

Eigen::MatrixXd ChordFactor::ToTransformed(const Eigen::MatrixXd& C) const {
  if (orthogonal) return U1.transpose() * C * U1;
  const Eigen::MatrixXd Z = lu_p.solve(C);
  return lu_p.solve(Z.transpose()).transpose();
}

Eigen::MatrixXd ChordFactor::SolveAdjoint(const Eigen::MatrixXd& C) const {
  // W = U1 V U1' with Lambda V + V Lambda' = P^-1 C P^-T (continuous) or
  // Lambda V Lambda' - V = P^-1 C P^-T (discrete); reversing rows and columns (J) turns
  // these lower quasi-triangular equations into upper ones in J Lambda' J.
  Eigen::MatrixXd C1 = ToTransformed(C);
  if (cayley) {
    const Eigen::MatrixXd IT = Eigen::MatrixXd::Identity(Lambda.rows(), Lambda.cols()) - Lambda;
    C1 = 0.5 * (IT * C1 * IT.transpose());
  }
  Eigen::MatrixXd V = Flip(C1);
  if (discrete)
    SolveQuasiTriangular(&Lambda_flip, &Lambda_flip, nullptr, nullptr, -1.0, blocks_flip, V);
  else
    SolveQuasiTriangular(&Lambda_flip, nullptr, nullptr, &Lambda_flip, 1.0, blocks_flip, V);
  V = Flip(V);
  return U1 * V * U1.transpose();
}

void ChordFactor::FinishBlocks() {
  blocks = lapack::DiagonalBlockStarts(Lambda);
  Lambda_flip = Flip(Lambda.transpose());
  blocks_flip = lapack::DiagonalBlockStarts(Lambda_flip);
  available = true;
}

bool ClosedLoopChord(const Eigen::MatrixXd& Ac, bool discrete, ChordFactor& chord, double& worst,
                     std::string& message) {
  lapack::RealSchur schur = lapack::ComputeRealSchur(Ac, true);
  if (schur.info != 0) {
    message = "the QR algorithm did not converge on the closed loop, info " +
              std::to_string(schur.info);
    return false;
  }
  const Eigen::Index n = Ac.rows();
  worst = discrete ? 0.0 : -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i)
    worst = discrete ? std::max(worst, std::abs(std::complex<double>(schur.wr(i), schur.wi(i))))
                     : std::max(worst, schur.wr(i));
  chord = ChordFactor{};
  chord.discrete = discrete;
  chord.orthogonal = true;
  chord.U1 = std::move(schur.U);
  chord.Lambda = std::move(schur.T);
  chord.FinishBlocks();
  return true;
}

}  // namespace galata::riccati::detail

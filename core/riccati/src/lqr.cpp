#include "galata/riccati/lqr.hpp"

#include "galata/riccati/care.hpp"
#include "galata/riccati/dare.hpp"

namespace galata::riccati {

namespace {
LqrResult FromRiccati(RiccatiResult riccati) {
  LqrResult out;
  if (riccati.ok()) {
    out.gain = riccati.gain;
    out.solution = riccati.solution;
    out.closed_loop_poles = riccati.closed_loop_eigenvalues;
  }
  out.riccati = std::move(riccati);
  return out;
}
}  // namespace

LqrResult Lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
              const Eigen::MatrixXd& R, const Eigen::MatrixXd& S, const RiccatiOptions& options) {
  return FromRiccati(SolveCare(A, B, Q, R, S, Eigen::MatrixXd(), options));
}

LqrResult DLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
               const Eigen::MatrixXd& R, const Eigen::MatrixXd& S, const RiccatiOptions& options) {
  return FromRiccati(SolveDare(A, B, Q, R, S, Eigen::MatrixXd(), options));
}

}  // namespace galata::riccati

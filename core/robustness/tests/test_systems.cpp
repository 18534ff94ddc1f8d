#include "test_systems.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace galata::robustness::testing {

void ShiftLeftOf(Eigen::MatrixXd& a, double abscissa) {
  const Eigen::VectorXcd e = Eigenvalues(a);
  a.diagonal().array() -= e.real().maxCoeff() - abscissa;
}

Eigen::MatrixXcd DirectResponse(const StateSpace& s, Complex point) {
  const Eigen::Index n = s.A.rows();
  const Eigen::MatrixXcd m = point * Eigen::MatrixXcd::Identity(n, n) - s.A.cast<Complex>();
  const Eigen::MatrixXcd x = m.partialPivLu().solve(s.B.cast<Complex>());
  return s.C.cast<Complex>() * x + s.D.cast<Complex>();
}

Eigen::VectorXcd Eigenvalues(const Eigen::MatrixXd& a) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues();
}

Eigen::VectorXcd Eigenvalues(const Eigen::MatrixXcd& a) {
  return Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(a, false).eigenvalues();
}

Eigen::VectorXd SingularValues(const Eigen::MatrixXcd& m) {
  return Eigen::JacobiSVD<Eigen::MatrixXcd>(m).singularValues();
}

Eigen::MatrixXcd LuSolve(const Eigen::MatrixXcd& m, const Eigen::MatrixXcd& rhs) {
  return m.partialPivLu().solve(rhs);
}

}  // namespace galata::robustness::testing

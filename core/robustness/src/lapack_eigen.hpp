#pragma once
// Thin wrappers over the LAPACK eigenvalue drivers this library needs (internal header).
#include <Eigen/Core>

namespace galata::robustness::detail {

struct Eigenvalues {
  Eigen::VectorXcd values;
  bool ok = false;  // false when LAPACK reported an error or did not converge
};

// Eigenvalues of a general real matrix (DGEEV: balancing, Hessenberg reduction, QR).
Eigenvalues GeneralEigenvalues(Eigen::MatrixXd matrix);

// Eigenvalues with error bounds (DGEEVX: permutation and scaling, reciprocal condition
// numbers): the first-order bound eps ||A_bal||_1 / rcond_i, raised to the spread of a
// k-fold cluster where k computed values lie within ||A|| (m eps)^(1/k) of each other, never
// above Elsner's bound; 0 for an eigenvalue the permutation isolates (a diagonal entry, exact)
// or a 1 x 1 remaining block.
struct ConditionedEigenvalues {
  Eigen::VectorXcd values;
  Eigen::VectorXd error_bounds;
  bool ok = false;
};
ConditionedEigenvalues EigenvaluesWithErrorBounds(Eigen::MatrixXd matrix);

// Eigenvalues of a matrix already in upper Hessenberg form (DHSEQR).
Eigenvalues HessenbergEigenvalues(Eigen::MatrixXd hessenberg);

// Generalised eigenvalues alpha_i / beta_i of the pencil M - lambda N (DGGEV, QZ). An infinite
// eigenvalue has beta = 0.
struct GeneralizedEigenvalues {
  Eigen::VectorXcd alpha;
  Eigen::VectorXd beta;
  bool ok = false;
};
GeneralizedEigenvalues PencilEigenvalues(Eigen::MatrixXd m, Eigen::MatrixXd n);

}  // namespace galata::robustness::detail

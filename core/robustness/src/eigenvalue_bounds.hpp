#pragma once
// Eigenvalues with error bounds, for the stability certificate (internal header).
#include <Eigen/Core>

namespace galata::robustness::detail {

// From DGEEVX (galata::lapack::BalancedEigenvalues): the first-order bound eps ||A_bal||_1 /
// rcond_i, raised to the spread of a k-fold cluster where k computed values lie within
// ||A|| (m eps)^(1/k) of each other, never above Elsner's bound; 0 for an eigenvalue the
// permutation isolates (a diagonal entry, exact) or a 1 x 1 remaining block.
struct ConditionedEigenvalues {
  Eigen::VectorXcd values;
  Eigen::VectorXd error_bounds;
  bool ok = false;
};
ConditionedEigenvalues EigenvaluesWithErrorBounds(const Eigen::MatrixXd& matrix);

}  // namespace galata::robustness::detail

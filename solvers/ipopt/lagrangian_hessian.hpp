#pragma once
// The Lagrangian Hessian of a Program, sigma d2f + sum_j y_j d2c_j, by second-order central
// differences of L(x) = sigma f(x) + y'c(x): exact for quadratic programs up to rounding,
// O(h^2) otherwise, with h_i = 1.2e-4 max(|x_i|, scale_i) (h ~ eps^(1/4) balances the O(h^2)
// truncation against the O(eps / h^2) rounding). 2 n^2 + 1 evaluations of L.
#include "galata/problems/program.hpp"

namespace galata::ipopt_detail {

// Fills the lower triangle row by row ((0,0), (1,0), (1,1), (2,0), ...: n (n + 1) / 2 values).
// False when the program's functions fail or L is not finite at a difference point.
bool DifferencedLagrangianHessian(const Program& program, const double* x, double sigma,
                                  const double* y, double* lower_values, int& evaluations);

}  // namespace galata::ipopt_detail

#pragma once
// Linearisation about a trim point, two independent ways: central differences with a
// Richardson error estimate per entry, and forward-mode automatic differentiation (dual
// numbers through the same templated functor). Each checks the other.
#include <string>

#include "galata/problems/flight_dynamics.hpp"

namespace galata {

enum class LinearizationMethod { kCentralDifference, kAutodiff };
const char* ToString(LinearizationMethod m);

Linearization Linearize(const AircraftModel& model, const Eigen::VectorXd& x0,
                        const Eigen::VectorXd& u0, LinearizationMethod method);
// Exact up to rounding; throws std::runtime_error when the model cannot be evaluated.
Linearization LinearizeByAutodiff(const AircraftModel& model, const Eigen::VectorXd& x0,
                                  const Eigen::VectorXd& u0);

struct LinearizationComparison {
  double max_abs_difference = 0.0;
  // |AD - FD| / max(|AD_ij|, largest |AD| in row i of [A B]): relative to the scale of the
  // state derivative the entry feeds, so that an entry zero up to rounding cannot dominate.
  double max_rel_difference = 0.0;
  double max_ratio_to_estimate = 0.0;  // |AD - FD| / FD estimate: <= 1 means within the estimate
  bool within_estimate = false;
  std::string worst_entry;             // "A[w_m_s][q_rad_s]" of the largest ratio
};
LinearizationComparison CompareLinearizations(const Linearization& finite_difference,
                                              const Linearization& autodiff);

}  // namespace galata

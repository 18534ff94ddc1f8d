#include "galata/analyses/linearize.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "galata/problems/program.hpp"

namespace galata {

const char* ToString(LinearizationMethod m) {
  return m == LinearizationMethod::kAutodiff ? "autodiff" : "fd";
}

namespace {

// The flight dynamics as one function of [x u], for the dual-number Jacobian.
struct StackedFlightDynamics {
  const FlightDynamics& f;
  int num_inputs() const { return kNumFlightStates + kNumFlightInputs; }
  int num_outputs() const { return kNumFlightStates; }
  template <typename T>
  bool operator()(const T* xu, T* xdot) const {
    return f(xu, xu + kNumFlightStates, xdot);
  }
};

}  // namespace

Linearization LinearizeByAutodiff(const AircraftModel& model, const Eigen::VectorXd& x0,
                                  const Eigen::VectorXd& u0) {
  if (x0.size() != kNumFlightStates || u0.size() != kNumFlightInputs)
    throw std::invalid_argument("LinearizeByAutodiff: expected 12 states and 4 inputs");
  const FlightDynamics dynamics(model);
  const StackedFlightDynamics f{dynamics};
  constexpr int kIn = kNumFlightStates + kNumFlightInputs;
  Eigen::Matrix<double, kIn, 1> xu;
  xu << x0, u0;
  Eigen::Matrix<double, kNumFlightStates, 1> xdot;
  Eigen::Matrix<double, kNumFlightStates, kIn, Eigen::RowMajor> jacobian;
  if (!DualJacobian(f, kIn, kNumFlightStates, xu.data(), xdot.data(), jacobian.data()) || !jacobian.allFinite())
    throw std::runtime_error("LinearizeByAutodiff: the model cannot be evaluated at the point");
  Linearization lin;
  lin.method = "autodiff_forward_dual";
  lin.x0 = x0;
  lin.u0 = u0;
  lin.A = jacobian.leftCols(kNumFlightStates);
  lin.B = jacobian.rightCols(kNumFlightInputs);
  lin.function_evaluations = (kIn + kJacobianStride - 1) / kJacobianStride;
  return lin;
}

Linearization Linearize(const AircraftModel& model, const Eigen::VectorXd& x0,
                        const Eigen::VectorXd& u0, LinearizationMethod method) {
  if (method == LinearizationMethod::kAutodiff) return LinearizeByAutodiff(model, x0, u0);
  return LinearizeByCentralDifferences(model, x0, u0);
}

LinearizationComparison CompareLinearizations(const Linearization& fd, const Linearization& ad) {
  LinearizationComparison c;
  c.within_estimate = true;
  // An entry is compared on the scale of its row of [A B] (the state derivative it feeds): an
  // entry that is zero up to rounding says nothing on its own scale.
  const Eigen::VectorXd row_scale =
      ad.A.cwiseAbs().rowwise().maxCoeff().cwiseMax(ad.B.cwiseAbs().rowwise().maxCoeff());
  auto scan = [&](const Eigen::MatrixXd& f, const Eigen::MatrixXd& a, const Eigen::MatrixXd& e,
                  const char* which, const std::vector<std::string>& cols) {
    for (int i = 0; i < f.rows(); ++i) {
      for (int j = 0; j < f.cols(); ++j) {
        const double d = std::abs(f(i, j) - a(i, j));
        c.max_abs_difference = std::max(c.max_abs_difference, d);
        const double scale = std::max(std::abs(a(i, j)), row_scale(i));
        if (scale > 0.0) c.max_rel_difference = std::max(c.max_rel_difference, d / scale);
        const double estimate = e.size() ? e(i, j) : 0.0;
        const double ratio = d == 0.0 ? 0.0 : (estimate > 0.0 ? d / estimate : std::numeric_limits<double>::infinity());
        if (ratio > 1.0) c.within_estimate = false;
        if (ratio > c.max_ratio_to_estimate || c.worst_entry.empty()) {
          c.max_ratio_to_estimate = std::max(c.max_ratio_to_estimate, ratio);
          c.worst_entry = std::string(which) + "[" + FlightStateNames()[i] + "][" + cols[j] + "]";
        }
      }
    }
  };
  scan(fd.A, ad.A, fd.A_error_estimate, "A", FlightStateNames());
  scan(fd.B, ad.B, fd.B_error_estimate, "B", FlightInputNames());
  return c;
}

}  // namespace galata

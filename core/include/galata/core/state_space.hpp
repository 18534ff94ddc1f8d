#pragma once
// A linear time-invariant system in state-space form,
//   continuous:  x' = A x + B u,        y = C x + D u
//   discrete:    x[k+1] = A x[k] + B u[k], y[k] = C x[k] + D u[k], sample time Ts > 0.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "galata/core/evidence.hpp"

namespace galata {

struct StateSpace {
  Eigen::MatrixXd A, B, C, D;
  double sample_time_s = 0.0;  // 0: continuous time
  std::vector<std::string> states, inputs, outputs;  // optional names (empty or full length)

  int num_states() const { return static_cast<int>(A.rows()); }
  int num_inputs() const { return static_cast<int>(B.cols()); }
  int num_outputs() const { return static_cast<int>(C.rows()); }
  TimeDomain domain() const {
    return sample_time_s > 0.0 ? TimeDomain::kDiscrete : TimeDomain::kContinuous;
  }
  bool is_discrete() const { return domain() == TimeDomain::kDiscrete; }

  // Throws std::invalid_argument naming the matrix and the sizes when the dimensions are
  // inconsistent, an entry is NaN or infinite, the sample time is negative or non-finite, or
  // a name list has the wrong length.
  void Validate() const;
};

}  // namespace galata

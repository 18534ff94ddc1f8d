#pragma once
// A small program shared by the solver tests: f = x0 x1 + x0^2 + 2 x1^2 + x0 exp(x2) subject
// to c0 = x0 x2 + x1, c1 = x1^2 - x2 x0^2. Every second derivative is known in closed form,
// cross terms included.
#include <cmath>

namespace galata::testing {

struct CoupledObjective {
  int num_inputs() const { return 3; }
  int num_outputs() const { return 1; }
  template <typename T>
  bool operator()(const T* x, T* f) const {
    using std::exp;
    f[0] = x[0] * x[1] + x[0] * x[0] + T(2.0) * x[1] * x[1] + x[0] * exp(x[2]);
    return true;
  }
};

struct CoupledEquations {
  int num_inputs() const { return 3; }
  int num_outputs() const { return 2; }
  template <typename T>
  bool operator()(const T* x, T* c) const {
    c[0] = x[0] * x[2] + x[1];
    c[1] = x[1] * x[1] - x[2] * x[0] * x[0];
    return true;
  }
};

}  // namespace galata::testing

#pragma once
// The solver-facing form every problem is lowered to: variables with bounds and a start point,
// equations r(x) = 0 (solved, or minimised in the least-squares sense), an optional scalar
// objective to minimise subject to the equations, and the tolerance on max |r_i| that decides
// whether a point counts as a solution. A Program knows no solver.
#include <limits>
#include <memory>
#include <string>
#include <concepts>
#include <vector>

#include <Eigen/Core>

#include "galata/core/dual.hpp"

namespace galata {

struct VariableSpec {
  std::string name;
  double start = 0.0;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double scale = 1.0;  // typical magnitude, for solvers that scale their variables
};

// y = f(x) with fixed sizes, written once as a templated functor and evaluated here in
// double, and, when the functor is templated, differentiated exactly: the Jacobian route is
// captured at construction (forward-mode dual numbers, core/dual.hpp), so any solver can use
// it without knowing the functor's type.
class ProgramFunction {
 public:
  virtual ~ProgramFunction() = default;
  virtual int num_inputs() const = 0;
  virtual int num_outputs() const = 0;
  virtual bool Evaluate(const double* x, double* y) const = 0;
  // True when EvaluateWithJacobian gives exact derivatives (the functor is templated).
  virtual bool has_jacobian() const = 0;
  // y = f(x) and J = df/dx, row-major num_outputs x num_inputs. y comes from the same
  // evaluation as J (the dual numbers' values). False when the function cannot be evaluated
  // at x, or has no Jacobian route.
  virtual bool EvaluateWithJacobian(const double* x, double* y, double* jacobian_row_major) const = 0;
};

// The number of input directions differentiated per evaluation.
inline constexpr int kJacobianStride = 8;

template <typename Functor>
concept DifferentiableFunctor = requires(const Functor& f, const Dual<kJacobianStride>* x,
                                         Dual<kJacobianStride>* y) {
  { f(x, y) } -> std::convertible_to<bool>;
};

// y = f(x) and its Jacobian by forward-mode dual numbers, kJacobianStride directions at a time.
template <typename Functor>
bool DualJacobian(const Functor& f, int n, int m, const double* x, double* y, double* jacobian) {
  using D = Dual<kJacobianStride>;
  std::vector<D> xd(n), yd(m);
  int start = 0;
  do {  // once at least, so that y is set when there are no inputs
    for (int i = 0; i < n; ++i)
      xd[i] = (i >= start && i < start + kJacobianStride) ? D(x[i], i - start) : D(x[i]);
    if (!f(xd.data(), yd.data())) return false;
    if (start == 0)
      for (int r = 0; r < m; ++r) y[r] = yd[r].a;
    for (int r = 0; r < m; ++r)
      for (int k = 0; k < kJacobianStride && start + k < n; ++k) jacobian[r * n + start + k] = yd[r].v[k];
    start += kJacobianStride;
  } while (start < n);
  return true;
}

// Wraps a functor with `bool operator()(const T* x, T* y) const` (templated on T, or for
// double only) and `int num_inputs() const`, `int num_outputs() const`.
template <typename Functor>
class FunctorProgramFunction final : public ProgramFunction {
 public:
  explicit FunctorProgramFunction(Functor f) : f_(std::move(f)) {}
  int num_inputs() const override { return f_.num_inputs(); }
  int num_outputs() const override { return f_.num_outputs(); }
  bool Evaluate(const double* x, double* y) const override { return f_(x, y); }
  bool has_jacobian() const override { return DifferentiableFunctor<Functor>; }
  bool EvaluateWithJacobian(const double* x, double* y, double* jacobian) const override {
    if constexpr (DifferentiableFunctor<Functor>) {
      return DualJacobian(f_, num_inputs(), num_outputs(), x, y, jacobian);
    } else {
      return false;
    }
  }
  const Functor& typed() const { return f_; }

 private:
  Functor f_;
};

template <typename Functor>
std::shared_ptr<const ProgramFunction> MakeProgramFunction(Functor f) {
  return std::make_shared<const FunctorProgramFunction<Functor>>(std::move(f));
}

struct Program {
  std::string name;
  std::vector<VariableSpec> variables;
  std::vector<std::string> equation_names;
  std::shared_ptr<const ProgramFunction> equations;  // r(x) = 0; optional when there is an objective
  std::shared_ptr<const ProgramFunction> objective;  // optional: minimise f(x) (one output)
  std::string objective_name;
  double tolerance = 1e-9;  // on max |r_i|

  int num_variables() const { return static_cast<int>(variables.size()); }
  int num_equations() const { return equations ? equations->num_outputs() : 0; }
  bool is_square() const { return num_equations() == num_variables(); }
  Eigen::VectorXd Start() const;
  Eigen::VectorXd Lower() const;
  Eigen::VectorXd Upper() const;

  // Throws std::invalid_argument for inconsistent sizes, inverted or NaN bounds, a start point
  // outside the bounds, neither equations nor an objective or a non-positive tolerance.
  void Validate() const;

  // max |r_i(x)|, or +inf if the equations cannot be evaluated at x.
  double ResidualNorm(const Eigen::VectorXd& x) const;
  // Largest distance outside the bounds (0 inside).
  double BoundViolation(const Eigen::VectorXd& x) const;
};

}  // namespace galata

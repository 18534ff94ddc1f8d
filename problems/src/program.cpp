#include "galata/problems/program.hpp"

#include <cmath>
#include <stdexcept>

namespace galata {

Eigen::VectorXd Program::Start() const {
  Eigen::VectorXd x(num_variables());
  for (int i = 0; i < num_variables(); ++i) x(i) = variables[i].start;
  return x;
}
Eigen::VectorXd Program::Lower() const {
  Eigen::VectorXd x(num_variables());
  for (int i = 0; i < num_variables(); ++i) x(i) = variables[i].lower;
  return x;
}
Eigen::VectorXd Program::Upper() const {
  Eigen::VectorXd x(num_variables());
  for (int i = 0; i < num_variables(); ++i) x(i) = variables[i].upper;
  return x;
}

void Program::Validate() const {
  auto fail = [this](const std::string& what) {
    throw std::invalid_argument("Program '" + name + "': " + what);
  };
  if (variables.empty()) fail("has no variables");
  if (!equations && !objective) fail("has neither equations nor an objective");
  if (equations && equations->num_inputs() != num_variables())
    fail("the equations take " + std::to_string(equations->num_inputs()) + " inputs for " +
         std::to_string(num_variables()) + " variables");
  if (!equation_names.empty() && static_cast<int>(equation_names.size()) != num_equations())
    fail("equation_names lists " + std::to_string(equation_names.size()) + " names for " +
         std::to_string(num_equations()) + " equations");
  if (objective && (objective->num_inputs() != num_variables() || objective->num_outputs() != 1))
    fail("the objective must map the variables to one value");
  if (!(tolerance > 0.0) || !std::isfinite(tolerance)) fail("tolerance must be positive");
  for (const auto& v : variables) {
    if (std::isnan(v.lower) || std::isnan(v.upper) || !std::isfinite(v.start))
      fail("variable '" + v.name + "' has a NaN bound or a non-finite start");
    if (!(v.lower <= v.upper)) fail("variable '" + v.name + "' has lower bound above upper bound");
    if (!(v.scale > 0.0) || !std::isfinite(v.scale)) fail("variable '" + v.name + "' needs a positive scale");
    if (v.start < v.lower || v.start > v.upper)
      fail("variable '" + v.name + "' starts outside its bounds");
  }
}

double Program::ResidualNorm(const Eigen::VectorXd& x) const {
  if (x.size() != num_variables()) return std::numeric_limits<double>::infinity();
  if (!equations) return 0.0;
  Eigen::VectorXd r(num_equations());
  if (!equations->Evaluate(x.data(), r.data()) || !r.allFinite())
    return std::numeric_limits<double>::infinity();
  return r.size() ? r.lpNorm<Eigen::Infinity>() : 0.0;
}

double Program::BoundViolation(const Eigen::VectorXd& x) const {
  double worst = 0.0;
  for (int i = 0; i < num_variables(); ++i) {
    worst = std::max(worst, variables[i].lower - x(i));
    worst = std::max(worst, x(i) - variables[i].upper);
  }
  return worst;
}

}  // namespace galata

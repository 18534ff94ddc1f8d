#include "example_support.hpp"

#include <cmath>
#include <stdexcept>

namespace galata::riccati {

const char* ToString(ExpectedOutcome outcome) {
  switch (outcome) {
    case ExpectedOutcome::kStabilisingSolution: return "stabilising solution";
    case ExpectedOutcome::kNoStabilisingSolution: return "no stabilising solution";
    case ExpectedOutcome::kBeyondDoublePrecision: return "beyond double precision";
  }
  return "unknown";
}

std::string BenchmarkExample::Id() const {
  return std::string(collection == Collection::kCarex ? "carex." : "darex.") +
         std::to_string(group) + "." + std::to_string(number);
}

std::string BenchmarkExample::Identifier() const {
  std::string out;
  bool underscore = false;
  for (char ch : label) {
    const bool keep = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9');
    if (keep) {
      out += ch;
      underscore = false;
    } else if (!underscore && !out.empty()) {
      out += '_';
      underscore = true;
    }
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

namespace detail {

BenchmarkExample StartExample(Collection collection, int group, int number, const std::string& title) {
  BenchmarkExample e;
  e.collection = collection;
  e.group = group;
  e.number = number;
  e.title = title;
  return e;
}

void RejectExample(const char* function, const std::string& id, const std::string& why) {
  throw std::invalid_argument(std::string(function) + ": example " + id + ": " + why);
}

Eigen::MatrixXd SymmetricFromLower(const Eigen::MatrixXd& M) {
  Eigen::MatrixXd S = M.triangularView<Eigen::Lower>();
  S.triangularView<Eigen::StrictlyUpper>() = M.transpose().triangularView<Eigen::StrictlyUpper>();
  return S;
}

Eigen::MatrixXd HouseholderV() {
  return Eigen::MatrixXd::Identity(3, 3) - (2.0 / 3.0) * Eigen::MatrixXd::Ones(3, 3);
}

Eigen::MatrixXd Gram(const Eigen::MatrixXd& C, const Eigen::MatrixXd& W) {
  const Eigen::MatrixXd Q = C.transpose() * W * C;
  return 0.5 * (Q + Q.transpose());
}

DataFile LoadData(const std::string& file_name) {
  return ParseDataFile(EmbeddedDataFile(file_name), file_name);
}

std::string ParameterText(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

std::vector<double> ParametersOrDefaults(const char* function, const std::string& id,
                                         const ExampleParameters& p,
                                         const std::vector<double>& defaults) {
  if (p.values.empty()) return defaults;
  if (p.values.size() != defaults.size())
    throw std::invalid_argument(std::string(function) + ": example " + id + " takes " +
                                std::to_string(defaults.size()) + " parameter(s), " +
                                std::to_string(p.values.size()) + " given");
  for (double v : p.values)
    if (!std::isfinite(v))
      throw std::invalid_argument(std::string(function) + ": example " + id +
                                  ": parameters must be finite");
  return p.values;
}

void Label(BenchmarkExample& e, const std::vector<std::string>& names,
           const std::vector<double>& values, bool defaults, const std::string& extra) {
  e.default_parameters = defaults;
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    e.parameters.push_back({names[i], values[i]});
    text += (text.empty() ? "" : ", ") + names[i] + " = " + ParameterText(values[i]);
  }
  if (!extra.empty()) text += (text.empty() ? "" : ", ") + extra;
  e.label = std::string(e.collection == Collection::kCarex ? "CAREX " : "DAREX ") +
            std::to_string(e.group) + "." + std::to_string(e.number);
  if (!text.empty()) e.label += " (" + text + (defaults ? ", default" : "") + ")";
}

}  // namespace detail
}  // namespace galata::riccati

#pragma once
// Helpers shared by the CAREX and DAREX generators.
#include <sstream>
#include <string>

#include <Eigen/Core>

#include "galata/riccati_collections/benchmark_example.hpp"
#include "galata/riccati_collections/data_file.hpp"

namespace galata::riccati::detail {

// A new example of a collection, with its group, number and title; the rest is filled in by
// its generator.
BenchmarkExample StartExample(Collection collection, int group, int number, const std::string& title);

// The refusal of a generator (std::invalid_argument naming the function and the example).
[[noreturn]] void RejectExample(const char* function, const std::string& id, const std::string& why);

// 1-based element access, as the Fortran definitions are written.
inline double& At(Eigen::MatrixXd& M, int i, int j) { return M(i - 1, j - 1); }

// The symmetric matrix whose lower triangle is that of M (BB01AD packs the lower triangle).
Eigen::MatrixXd SymmetricFromLower(const Eigen::MatrixXd& M);

// V = I - (2/3) 1 1' (3 x 3), the orthogonal symmetric transformation of CAREX 2.6/DAREX 2.4.
Eigen::MatrixXd HouseholderV();

// Q = C' W C, symmetrized.
Eigen::MatrixXd Gram(const Eigen::MatrixXd& C, const Eigen::MatrixXd& W);

DataFile LoadData(const std::string& file_name);

// "1e-06", "10000000", "0.25": a short, exact-enough rendering of a parameter value.
std::string ParameterText(double v);

// The parameter vector: defaults unless given; throws std::invalid_argument for a wrong count.
std::vector<double> ParametersOrDefaults(const char* function, const std::string& id,
                                         const ExampleParameters& p,
                                         const std::vector<double>& defaults);

void Label(BenchmarkExample& e, const std::vector<std::string>& names,
           const std::vector<double>& values, bool defaults, const std::string& extra = "");

}  // namespace galata::riccati::detail

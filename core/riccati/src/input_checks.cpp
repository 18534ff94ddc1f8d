#include "input_checks.hpp"

#include "format.hpp"

#include <stdexcept>

namespace galata::riccati::detail {

std::string SizeText(const Eigen::MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

void RequireSquare(const char* function, const char* name, const Eigen::MatrixXd& M) {
  if (M.rows() != M.cols())
    throw std::invalid_argument(std::string(function) + ": " + name + " must be square, is " +
                                SizeText(M));
}

void RequireSize(const char* function, const char* name, const Eigen::MatrixXd& M,
                 Eigen::Index rows, Eigen::Index cols) {
  if (M.rows() != rows || M.cols() != cols)
    throw std::invalid_argument(std::string(function) + ": " + name + " must be " +
                                std::to_string(rows) + "x" + std::to_string(cols) + ", is " +
                                SizeText(M));
}

void RequireFinite(const char* function, const char* name, const Eigen::MatrixXd& M) {
  if (!M.allFinite())
    throw std::invalid_argument(std::string(function) + ": " + name + " (" + SizeText(M) +
                                ") has a NaN or infinite entry");
}

void RequireSymmetric(const char* function, const char* name, const Eigen::MatrixXd& M) {
  const double scale = M.cwiseAbs().maxCoeff();
  const double asymmetry = (M - M.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-10 * scale) {
    throw std::invalid_argument(std::string(function) + ": " + name + " (" + SizeText(M) +
                                ") must be symmetric; max |" + name + " - " + name +
                                "'| = " + Sig(asymmetry) + " against a largest entry of " +
                                Sig(scale));
  }
}

}  // namespace galata::riccati::detail

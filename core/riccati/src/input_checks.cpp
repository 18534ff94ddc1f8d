#include "input_checks.hpp"

#include <stdexcept>

#include "format.hpp"
#include "riccati_engine.hpp"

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

// The coefficients of a CARE or DARE, checked and with the optional S and E filled in.
Coefficients CheckCoefficients(const char* function, const Eigen::MatrixXd& A,
                               const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                               const Eigen::MatrixXd& R, const Eigen::MatrixXd& S,
                               const Eigen::MatrixXd& E) {
  RequireSquare(function, "A", A);
  const Eigen::Index n = A.rows(), m = B.cols();
  if (n == 0) throw std::invalid_argument(std::string(function) + ": A is empty (0 states)");
  RequireSize(function, "B", B, n, m);
  if (m == 0)
    throw std::invalid_argument(std::string(function) + ": B (" + SizeText(B) +
                                ") has no columns; with no input the equation is a Lyapunov "
                                "or Stein equation (SolveLyapunov, SolveStein)");
  RequireSize(function, "Q", Q, n, n);
  RequireSize(function, "R", R, m, m);
  Coefficients c;
  c.A = A;
  c.B = B;
  c.has_s = S.size() != 0;
  c.has_e = E.size() != 0;
  if (c.has_s) RequireSize(function, "S", S, n, m);
  if (c.has_e) RequireSize(function, "E", E, n, n);
  c.S = c.has_s ? S : Eigen::MatrixXd::Zero(n, m);
  c.E = c.has_e ? E : Eigen::MatrixXd::Identity(n, n);
  const char* names[] = {"A", "B", "Q", "R", "S", "E"};
  const Eigen::MatrixXd* ms[] = {&A, &B, &Q, &R, &c.S, &c.E};
  for (int i = 0; i < 6; ++i) RequireFinite(function, names[i], *ms[i]);
  RequireSymmetric(function, "Q", Q);
  RequireSymmetric(function, "R", R);
  c.Q = 0.5 * (Q + Q.transpose());
  c.R = 0.5 * (R + R.transpose());
  return c;
}

}  // namespace galata::riccati::detail

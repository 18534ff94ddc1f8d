#pragma once
// Systems with known transfer functions for the robustness tests, built independently of the
// code under test (companion forms and direct polynomial evaluation).
#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

#include "galata/core/state_space.hpp"

namespace galata::robustness::testing {

using Complex = std::complex<double>;
using Poly = std::vector<double>;  // coefficients, highest power first

inline Complex Horner(const Poly& p, Complex s) {
  Complex v = 0.0;
  for (double c : p) v = v * s + c;
  return v;
}

inline Poly Multiply(const Poly& a, const Poly& b) {
  Poly out(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) out[i + j] += a[i] * b[j];
  return out;
}

// Controllable companion form of num/den (proper: deg num <= deg den, den monic or not).
inline StateSpace FromTransferFunction(Poly num, Poly den, double sample_time_s = 0.0) {
  const double lead = den.front();
  for (double& c : den) c /= lead;
  for (double& c : num) c /= lead;
  const int n = static_cast<int>(den.size()) - 1;
  Poly b(static_cast<std::size_t>(n + 1), 0.0);
  std::copy(num.begin(), num.end(), b.begin() + static_cast<long>(b.size() - num.size()));
  StateSpace s;
  s.sample_time_s = sample_time_s;
  s.A = Eigen::MatrixXd::Zero(n, n);
  s.B = Eigen::MatrixXd::Zero(n, 1);
  s.C = Eigen::MatrixXd::Zero(1, n);
  s.D = Eigen::MatrixXd::Constant(1, 1, b[0]);
  for (int i = 0; i + 1 < n; ++i) s.A(i, i + 1) = 1.0;
  for (int j = 0; j < n; ++j) {
    s.A(n - 1, j) = -den[static_cast<std::size_t>(n - j)];
    // C = (b_k - b_0 a_k) for the strictly proper part, reversed to match the companion.
    s.C(0, j) = b[static_cast<std::size_t>(n - j)] - b[0] * den[static_cast<std::size_t>(n - j)];
  }
  if (n > 0) s.B(n - 1, 0) = 1.0;
  return s;
}

// Shifts A so that its rightmost eigenvalue has real part `abscissa`.
void ShiftLeftOf(Eigen::MatrixXd& a, double abscissa);

// A stable system with n states drawn from a fixed seed: random A shifted left.
inline StateSpace RandomStable(int n, unsigned seed, int inputs = 1, int outputs = 1,
                               double margin = 0.05) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  StateSpace s;
  s.A.resize(n, n);
  for (int i = 0; i < n * n; ++i) s.A.data()[i] = normal(gen) / std::sqrt(static_cast<double>(n));
  s.B.resize(n, inputs);
  s.C.resize(outputs, n);
  s.D = Eigen::MatrixXd::Zero(outputs, inputs);
  for (int i = 0; i < s.B.size(); ++i) s.B.data()[i] = normal(gen);
  for (int i = 0; i < s.C.size(); ++i) s.C.data()[i] = normal(gen);
  ShiftLeftOf(s.A, -margin);
  return s;
}

// Block-diagonal modal system: one lightly damped pair per (w_n, zeta), random residues.
inline StateSpace ModalSystem(const std::vector<double>& wn, const std::vector<double>& zeta,
                              unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  const int n = 2 * static_cast<int>(wn.size());
  StateSpace s;
  s.A = Eigen::MatrixXd::Zero(n, n);
  s.B = Eigen::MatrixXd::Zero(n, 1);
  s.C = Eigen::MatrixXd::Zero(1, n);
  s.D = Eigen::MatrixXd::Zero(1, 1);
  for (std::size_t k = 0; k < wn.size(); ++k) {
    const int i = 2 * static_cast<int>(k);
    const double w = wn[k], z = zeta[k];
    s.A(i, i + 1) = 1.0;
    s.A(i + 1, i) = -w * w;
    s.A(i + 1, i + 1) = -2.0 * z * w;
    s.B(i + 1, 0) = u(gen) * w;
    s.C(0, i) = u(gen) * w;
  }
  return s;
}

// SISO loops of several kinds: integrators, resonances, conditional stability, a right-half
// plane zero, seeded random and lightly damped modal systems.
inline std::vector<StateSpace> LoopCatalogue() {
  std::vector<StateSpace> loops;
  loops.push_back(FromTransferFunction({1.0}, {1.0, 3.0, 2.0, 0.0}));
  loops.push_back(FromTransferFunction({25.0}, {1.0, 10.0, 10.0, 10.0}));
  // An integrator and a sharp resonance: three gain crossovers.
  loops.push_back(FromTransferFunction({12.5}, {1.0, 0.2, 25.0, 0.0}));
  // Conditionally stable: K (s + 1)^2 / (s^3 (s + 10)^2).
  loops.push_back(FromTransferFunction({300.0, 600.0, 300.0},
                                       Multiply({1.0, 0.0, 0.0, 0.0}, {1.0, 20.0, 100.0})));
  // Stiff: corners from 1e-4 to 1e5 rad/s, a gain crossover near 0.02 rad/s.
  loops.push_back(FromTransferFunction(
      {30.0, 3.0}, Multiply(Multiply(Multiply({1.0, 0.0}, {1e-4, 1.0}), {1e-5, 1.0}), {1e4, 1.0})));
  // Non-minimum phase with a zero in the right half plane.
  loops.push_back(FromTransferFunction({-2.0, 4.0}, {1.0, 3.0, 4.0, 2.0}));
  for (unsigned seed : {1u, 2u, 3u}) {
    StateSpace s = RandomStable(8, seed);
    s.C *= 3.0;
    loops.push_back(s);
  }
  loops.push_back(ModalSystem({0.3, 2.0, 15.0}, {0.01, 0.002, 0.05}, 4));
  return loops;
}

// Seeded random stable systems, SISO and MIMO, and a lightly damped modal system.
inline std::vector<StateSpace> RandomSystems() {
  std::vector<StateSpace> out;
  for (unsigned seed = 1; seed <= 6; ++seed) out.push_back(RandomStable(10, seed));
  for (unsigned seed = 7; seed <= 9; ++seed) out.push_back(RandomStable(8, seed, 3, 2));
  out.push_back(ModalSystem({0.5, 2.0, 9.0}, {0.002, 0.01, 0.001}, 3));
  return out;
}

// G(jw) = C (jwI - A)^-1 B + D by a dense complex LU on the unreduced matrix.
Eigen::MatrixXcd DirectResponse(const StateSpace& s, Complex point);

// Eigen's dense decompositions, instantiated once here rather than in every test file: the
// eigenvalues of a real or complex matrix, the singular values of a complex one (Jacobi), and
// the solution of m x = rhs by partial-pivot LU.
Eigen::VectorXcd Eigenvalues(const Eigen::MatrixXd& a);
Eigen::VectorXcd Eigenvalues(const Eigen::MatrixXcd& a);
Eigen::VectorXd SingularValues(const Eigen::MatrixXcd& m);
Eigen::MatrixXcd LuSolve(const Eigen::MatrixXcd& m, const Eigen::MatrixXcd& rhs);

}  // namespace galata::robustness::testing

// CAREX group 4 (SLICOT BB01AD, CAREX version 2.0, Abels & Benner, SLICOT Working Note
// 1999-14): the examples of scalable size. Comments name the note's source of each example.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>

#include "carex_groups.hpp"
#include "example_support.hpp"

namespace galata::riccati::detail {

namespace {

using Eigen::MatrixXd;
constexpr const char* kFunction = kCarexFunction;

// Integral over [lo, hi] (clipped to the support) of the piecewise-linear hat function of node
// i on the grid k / (n + 1): the load and observation vectors of CAREX 4.2.
double HatIntegral(int i, int n, double lo, double hi) {
  const double h = 1.0 / (n + 1);
  const double a = std::max((i - 1) * h, lo), b = std::min((i + 1) * h, hi);
  if (a >= b) return 0.0;
  const double peak = i * h;
  auto rising = [&](double x) { return 0.5 * (n + 1) * x * x - (i - 1) * x; };   // int (n+1)x-(i-1)
  auto falling = [&](double x) { return (i + 1) * x - 0.5 * (n + 1) * x * x; };  // int (i+1)-(n+1)x
  double value = 0.0;
  const double m1 = std::min(b, peak);
  if (a < m1) value += rising(m1) - rising(a);
  const double m2 = std::max(a, peak);
  if (m2 < b) value += falling(b) - falling(m2);
  return value;
}

}  // namespace

BenchmarkExample CarexGroup4(int number, const ExampleParameters& p) {
  const std::string id = "4." + std::to_string(number);
  switch (number) {
    case 1: {  // Laub 1979, Ex. 6: ill-conditioned Riccati equation
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {1.0, 1.0});
      const int n = p.size == 0 ? 21 : p.size;
      if (n < 2) Reject(id, "needs n >= 2");
      BenchmarkExample e = Start(4, 1, "Laub 1979, Ex. 6: ill-conditioned Riccati equation");
      e.A = MatrixXd::Zero(n, n);
      for (int i = 0; i + 1 < n; ++i) e.A(i, i + 1) = 1.0;
      e.B = MatrixXd::Zero(n, 1);
      e.B(n - 1, 0) = 1.0;
      e.C = MatrixXd::Zero(1, n);
      e.C(0, 0) = 1.0;
      e.W = MatrixXd::Constant(1, 1, v[0]);
      e.Q = detail::Gram(e.C, e.W);
      e.R = MatrixXd::Constant(1, 1, v[1]);
      // The condition number grows geometrically with n, by about 3.2 per integrator (4e10 at
      // n = 21, 5e12 at n = 25, 1.5e14 at n = 28; measured by
      // CarexValidation.Example41ConditionGrowsGeometrically): at n = 30 it is within a factor
      // of four of 1/eps, beyond it from n = 31, and the stable subspace is numerically not a
      // graph (the solver refuses from n = 29 on).
      if (n >= 30 && v[0] == 1.0 && v[1] == 1.0) {
        e.expected = ExpectedOutcome::kBeyondDoublePrecision;
        e.expectation = "condition number at or beyond 1/eps for n >= 30 (about 3.2x per added integrator)";
      }
      detail::Label(e, {"q", "r"}, v, p.values.empty() && p.size == 0,
                    "n = " + std::to_string(n));
      return e;
    }
    case 2: {  // Rosen/Wang 1992: LQ control of 1-D heat flow (finite elements)
      const auto v = detail::ParametersOrDefaults(kFunction, id, p,
                                                  {0.01, 1.0, 1.0, 0.2, 0.3, 0.2, 0.3});
      const int n = p.size == 0 ? 100 : p.size;
      if (n < 2) Reject(id, "needs n >= 2");
      BenchmarkExample e = Start(4, 2, "Rosen/Wang 1992: lq control of 1-dimensional heat flow");
      const double np1 = n + 1.0;
      // Stiffness K = a (n+1) tridiag(1, -2, 1), mass M = tridiag(1, 4, 1) / (6 (n+1)),
      // A = M^-1 K, B = M^-1 b (hat integrals over [beta1, beta2]), C = c (over [gamma1, gamma2]).
      MatrixXd K = MatrixXd::Zero(n, n), M = MatrixXd::Zero(n, n);
      for (int i = 0; i < n; ++i) {
        K(i, i) = -2.0 * v[0] * np1;
        M(i, i) = 4.0 / (6.0 * np1);
        if (i + 1 < n) {
          K(i, i + 1) = K(i + 1, i) = v[0] * np1;
          M(i, i + 1) = M(i + 1, i) = 1.0 / (6.0 * np1);
        }
      }
      Eigen::VectorXd b(n), c(n);
      for (int i = 1; i <= n; ++i) {
        b(i - 1) = v[1] * HatIntegral(i, n, v[3], v[4]);
        c(i - 1) = v[2] * HatIntegral(i, n, v[5], v[6]);
      }
      Eigen::LDLT<MatrixXd> mass(M);
      e.A = mass.solve(K);
      e.B = mass.solve(b);
      e.C = c.transpose();
      e.W = MatrixXd::Identity(1, 1);
      e.Q = detail::Gram(e.C, e.W);
      e.R = MatrixXd::Identity(1, 1);
      detail::Label(e, {"a", "b", "c", "beta1", "beta2", "gamma1", "gamma2"}, v,
                    p.values.empty() && p.size == 0, "n = " + std::to_string(n));
      e.label = p.values.empty() ? "CAREX 4.2 (n = " + std::to_string(n) +
                                       (p.size == 0 ? ", default)" : ")")
                                 : e.label;
      return e;
    }
    case 3: {  // Hench et al. 1995: coupled springs, dashpots and masses, n = 2l
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {4.0, 4.0, 1.0});
      const int l = p.size == 0 ? 30 : p.size;
      if (l < 3) Reject(id, "needs l >= 3 masses");
      if (v[0] == 0.0) Reject(id, "mu must be nonzero");
      const double mu = v[0], delta = v[1], kappa = v[2];
      BenchmarkExample e = Start(4, 3, "Hench et al. 1995: coupled springs, dashpots and masses");
      const int n = 2 * l;
      e.A = MatrixXd::Zero(n, n);
      e.A.block(0, l, l, l) = MatrixXd::Identity(l, l);
      const double t = kappa / mu;
      At(e.A, l + 1, 1) = -t;
      At(e.A, l + 1, 2) = t;
      At(e.A, n, l - 1) = t;
      At(e.A, n, l) = -t;
      for (int i = 2; i <= l - 1; ++i) {
        At(e.A, l + i, i) = -2.0 * t;
        At(e.A, l + i, i + 1) = t;
        At(e.A, l + i, i - 1) = t;
      }
      e.A.block(l, l, l, l) = -(delta / mu) * MatrixXd::Identity(l, l);
      e.B = MatrixXd::Zero(n, 2);
      At(e.B, l + 1, 1) = 1.0 / mu;
      At(e.B, n, 2) = -1.0 / mu;
      e.C = e.W = e.Q = MatrixXd::Identity(n, n);
      e.R = MatrixXd::Identity(2, 2);
      detail::Label(e, {"mu", "delta", "kappa"}, v, p.values.empty() && p.size == 0,
                    "n = " + std::to_string(n));
      return e;
    }
    case 4: {  // Lang/Penzl 1994: rotating axle, l = 211 discs, n = 2l - 1 = 421
      if (!p.values.empty() || (p.size != 0 && p.size != 211))
        Reject(id, "is defined by its data file for l = 211 only");
      BenchmarkExample e = Start(4, 4, "Lang/Penzl 1994: rotating axle");
      const DataFile d = detail::LoadData("carex_4_4.dat");
      const Eigen::VectorXd mu = d.Get("mu"), dl = d.Get("delta"), gm = d.Get("gamma"),
                            kp = d.Get("kappa");
      const int l = static_cast<int>(mu.size());
      const int n = 2 * l - 1;
      // BB01AD's DWORK layout: mu(1..l), delta(l+1..2l), gamma(2l+1..3l-1), kappa(3l..4l-2).
      Eigen::VectorXd w(4 * l - 2);
      w << mu, dl, gm, kp;
      auto W = [&](int k) { return w(k - 1); };
      e.A = MatrixXd::Zero(n, n);
      e.A.block(l, 1, l - 1, l - 1) = MatrixXd::Identity(l - 1, l - 1);
      int pos = 2 * l + 1;
      At(e.A, 1, 2) = -W(pos) / W(1);
      for (int i = 2; i <= l; ++i) {
        const double t = W(pos) / W(i - 1), tt = W(pos) / W(i);
        if (i > 2) At(e.A, i - 1, i) = t;
        At(e.A, i, i) = -(t + tt);
        if (i < l) At(e.A, i + 1, i) = tt;
        ++pos;
      }
      pos = l;
      double t = W(pos + 1) / W(1);
      At(e.A, 1, 1) = -t;
      for (int i = 2; i <= l; ++i) {
        const double tt = t;
        t = W(pos + i) / W(i);
        const double sum = tt - t;
        At(e.A, i, 1) = -sum;
        At(e.A, i, i) -= t;
        for (int j = 2; j <= i - 2; ++j) At(e.A, i, j) = sum;
        if (i > 2) At(e.A, i, i - 1) += sum;
      }
      pos = 3 * l;
      At(e.A, 1, l + 1) = -W(3 * l) / W(1);
      for (int i = 2; i <= l; ++i) {
        const double a = W(pos) / W(i - 1), b = W(pos) / W(i);
        if (i > 2) At(e.A, i - 1, l + i - 1) = a;
        At(e.A, i, l + i - 1) = -(a + b);
        if (i < l) At(e.A, i + 1, l + i - 1) = b;
        ++pos;
      }
      e.B = MatrixXd::Zero(n, l);
      At(e.B, 1, 1) = 1.0 / W(1);
      for (int i = 1; i <= l; ++i) {
        const double inv = 1.0 / W(i);
        if (i > 1) At(e.B, i, i) = -inv;
        if (i < l) At(e.B, i + 1, i) = inv;
      }
      e.C = MatrixXd::Zero(l, n);
      e.W = MatrixXd::Zero(l, l);
      At(e.C, 1, 1) = 1.0;
      At(e.W, 1, 1) = 1.0;
      pos = 2 * l - 1;
      for (int i = 2; i <= l; ++i) {
        const double g = W(pos + i), k = W(pos + l + i - 1);
        At(e.C, i, i) = g;
        At(e.C, i, l + i - 1) = k;
        At(e.W, i, i) = 1.0 / (g * g + k * k);
      }
      e.Q = detail::Gram(e.C, e.W);
      e.R = MatrixXd::Identity(l, l);
      detail::Label(e, {}, {}, true);
      e.label = "CAREX 4.4 (l = 211, n = 421, default)";
      return e;
    }
    default:
      Reject(id, "group 4 has examples 1 to 4");
  }
}


}  // namespace galata::riccati::detail

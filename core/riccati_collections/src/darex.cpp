#include "galata/riccati_collections/darex.hpp"

#include <cmath>
#include <stdexcept>

#include "example_support.hpp"

// Every definition below follows SLICOT BB02AD (DAREX version 2.0, Abels & Benner, SLICOT
// Working Note 1999-16): matrices, default parameters and the closed-form solutions it
// provides (1.1, 1.3, 1.4, 2.1, 2.3-2.5, 4.1).

namespace galata::riccati {

namespace {

using detail::At;
using Eigen::MatrixXd;

constexpr const char* kFunction = "MakeDarex";

BenchmarkExample Start(int group, int number, const std::string& title) {
  return detail::StartExample(Collection::kDarex, group, number, title);
}

[[noreturn]] void Reject(const std::string& id, const std::string& why) { detail::RejectExample(kFunction, id, why); }

MatrixXd Diagonal(std::initializer_list<double> values) {
  MatrixXd D = MatrixXd::Zero(static_cast<Eigen::Index>(values.size()),
                              static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) D(i, i) = v, ++i;
  return D;
}

// Examples 1.5-1.8, 1.10, 1.11 read A and B from a data file.
void ReadAB(BenchmarkExample& e, const std::string& file) {
  const DataFile d = detail::LoadData(file);
  e.A = d.Get("A");
  e.B = d.Get("B");
}

BenchmarkExample Group1(int number, const ExampleParameters& p) {
  const std::string id = "1." + std::to_string(number);
  if (!p.values.empty() || p.size != 0) Reject(id, "takes no parameters");
  BenchmarkExample e;
  switch (number) {
    case 1:
      e = Start(1, 1, "Van Dooren 1981, Ex. II: singular R matrix");
      e.A = (MatrixXd(2, 2) << 2.0, -1.0, 1.0, 0.0).finished();
      e.B = (MatrixXd(2, 1) << 1.0, 0.0).finished();
      e.R = MatrixXd::Zero(1, 1);
      e.C = (MatrixXd(1, 2) << 0.0, 1.0).finished();
      e.W = MatrixXd::Identity(1, 1);
      e.Q = detail::Gram(e.C, e.W);
      e.exact_solution = MatrixXd::Identity(2, 2);
      break;
    case 2:
      e = Start(1, 2, "Ionescu/Weiss 1992: singular R matrix, nonzero S matrix");
      e.A = (MatrixXd(2, 2) << 0.0, 1.0, 0.0, -1.0).finished();
      e.B = (MatrixXd(2, 2) << 1.0, 0.0, 2.0, 1.0).finished();
      e.R = (MatrixXd(2, 2) << 9.0, 3.0, 3.0, 1.0).finished();
      e.Q = (MatrixXd(2, 2) << -4.0, -4.0, -4.0, 7.0).finished() / 11.0;
      e.S = (MatrixXd(2, 2) << 3.0, 1.0, -1.0, 7.0).finished();
      e.C = MatrixXd::Identity(2, 2);
      e.W = e.Q;
      break;
    case 3:
      e = Start(1, 3, "Jonckheere 1981: (A,B) controllable, no solution X <= 0");
      e.A = (MatrixXd(2, 2) << 0.0, 1.0, 0.0, 0.0).finished();
      e.B = (MatrixXd(2, 1) << 0.0, 1.0).finished();
      e.R = MatrixXd::Identity(1, 1);
      e.Q = (MatrixXd(2, 2) << 1.0, 2.0, 2.0, 4.0).finished();
      e.C = MatrixXd::Identity(2, 2);
      e.W = e.Q;
      e.exact_solution = (MatrixXd(2, 2) << 1.0, 2.0, 2.0, 2.0 + std::sqrt(5.0)).finished();
      break;
    case 4:
      e = Start(1, 4, "Sun 1998: R singular, Q non-definite");
      e.A = MatrixXd::Zero(3, 3);
      At(e.A, 1, 2) = 0.1;
      At(e.A, 2, 3) = 0.01;
      e.B = MatrixXd::Zero(3, 2);
      At(e.B, 1, 1) = 1.0;
      At(e.B, 3, 2) = 1.0;
      e.R = Diagonal({0.0, 1.0});
      e.Q = Diagonal({1e5, 1e3, -10.0});
      e.C = MatrixXd::Identity(3, 3);
      e.W = e.Q;
      // BB02AD returns X(3,3) = 0. Substituting X = diag(1e5, 1e3, x) gives the (3,3) entry of
      // the residual as 0.01^2 * 1e3 - x - 10 = -9.9 - x, so x = -9.9.
      e.exact_solution = Diagonal({1e5, 1e3, -9.9});
      break;
    case 5:
      e = Start(1, 5, "Ackerson/Fu 1970 : satellite control problem");
      ReadAB(e, "darex_1_5.dat");
      e.Q = MatrixXd::Zero(4, 4);
      At(e.Q, 1, 1) = 1.87;
      At(e.Q, 4, 1) = At(e.Q, 1, 4) = -0.244;
      At(e.Q, 2, 2) = 0.744;
      At(e.Q, 3, 2) = At(e.Q, 2, 3) = 0.205;
      At(e.Q, 3, 3) = 0.589;
      At(e.Q, 4, 4) = 1.048;
      e.C = MatrixXd::Identity(4, 4);
      e.W = e.Q;
      e.R = MatrixXd::Identity(2, 2);
      break;
    case 6:
      e = Start(1, 6, "Litkouhi 1983 : system with slow and fast modes");
      ReadAB(e, "darex_1_6.dat");
      e.Q = 0.01 * MatrixXd::Identity(4, 4);
      e.C = MatrixXd::Identity(4, 4);
      e.W = e.Q;
      e.R = MatrixXd::Identity(2, 2);
      break;
    case 7:
      e = Start(1, 7, "Lu/Lin 1993, Ex. 4.3");
      ReadAB(e, "darex_1_7.dat");
      e.C = (MatrixXd(4, 4) << 1.0, 1.0, 2.0, 4.0, 0.0, 1.0, 1.0, 2.0, 0.0, 0.0, 1.0, 1.0, 0.0,
             0.0, 0.0, 1.0).finished();
      e.W = (MatrixXd(4, 4) << 2.0, -1.0, 0.0, 0.0, -1.0, 2.0, -1.0, 0.0, 0.0, -1.0, 2.0, 0.0,
             0.0, 0.0, 0.0, 0.0).finished();
      e.Q = detail::Gram(e.C, e.W);
      e.R = MatrixXd::Identity(4, 4);
      break;
    case 8:
      e = Start(1, 8, "Gajic/Shen 1993, Section 2.7.4: chemical plant");
      ReadAB(e, "darex_1_8.dat");
      e.Q = e.C = e.W = MatrixXd::Identity(5, 5);
      e.R = MatrixXd::Identity(2, 2);
      break;
    case 9:
      e = Start(1, 9, "Davison/Wang 1974: nonzero S matrix");
      e.A = MatrixXd::Zero(6, 6);
      At(e.A, 1, 2) = At(e.A, 2, 3) = At(e.A, 4, 5) = At(e.A, 5, 6) = 1.0;
      e.B = MatrixXd::Zero(6, 2);
      At(e.B, 3, 1) = 1.0;
      At(e.B, 6, 2) = 1.0;
      e.C = MatrixXd::Zero(2, 6);
      At(e.C, 1, 1) = At(e.C, 1, 2) = 1.0;
      At(e.C, 2, 4) = 1.0;
      At(e.C, 2, 5) = -1.0;
      e.W = MatrixXd::Identity(2, 2);
      e.Q = detail::Gram(e.C, e.W);
      e.R = Diagonal({3.0, 1.0});
      e.S = MatrixXd::Zero(6, 2);
      At(e.S, 1, 1) = At(e.S, 2, 1) = At(e.S, 4, 1) = 1.0;
      At(e.S, 5, 1) = -1.0;
      break;
    case 10:
      e = Start(1, 10, "Patnaik et al. 1980: tubular ammonia reactor");
      ReadAB(e, "darex_1_10.dat");
      e.C = MatrixXd::Zero(2, 9);
      At(e.C, 1, 1) = 1.0;
      At(e.C, 2, 5) = 1.0;
      e.W = Diagonal({50.0, 50.0});
      e.Q = detail::Gram(e.C, e.W);
      e.R = MatrixXd::Identity(3, 3);
      break;
    case 11:
      e = Start(1, 11, "Sima 1996, Sec. 1.2.2: paper machine model error integrators");
      ReadAB(e, "darex_1_11.dat");
      At(e.A, 10, 10) = 1.0;
      At(e.A, 11, 11) = 1.0;
      e.C = MatrixXd::Zero(4, 11);
      At(e.C, 1, 6) = 15.0;
      At(e.C, 2, 7) = 7.0;
      At(e.C, 2, 8) = -0.5357e1;
      At(e.C, 2, 9) = -0.3943e1;
      At(e.C, 3, 10) = 1.0;
      At(e.C, 4, 11) = 1.0;
      e.W = Diagonal({0.5, 5.0, 0.5, 5.0});
      e.Q = detail::Gram(e.C, e.W);
      e.R = Diagonal({400.0, 700.0});
      break;
    case 12:
      e = Start(1, 12, "Sima 1996, Ex. 2.6: paper machine model with with disturbances");
      e.A = MatrixXd::Zero(13, 13);
      for (int i = 1; i <= 10; ++i) At(e.A, i, i + 1) = 1.0;
      At(e.A, 6, 7) = 0.0;
      At(e.A, 8, 9) = 0.0;
      At(e.A, 12, 12) = 1.0;
      At(e.A, 13, 13) = 1.0;
      At(e.A, 12, 1) = -0.3318e1;
      At(e.A, 13, 1) = -0.15484e1;
      At(e.A, 6, 6) = 0.7788;
      At(e.A, 8, 7) = -0.4724;
      At(e.A, 13, 7) = 0.3981;
      At(e.A, 8, 8) = 0.13746e1;
      At(e.A, 13, 8) = 0.5113;
      At(e.A, 13, 9) = 0.57865e1;
      At(e.A, 11, 11) = 0.8071;
      e.B = MatrixXd::Zero(13, 2);
      At(e.B, 6, 1) = 1.0;
      At(e.B, 8, 2) = 1.0;
      e.C = MatrixXd::Zero(4, 13);
      At(e.C, 1, 1) = 0.3318e1;
      At(e.C, 2, 1) = 0.15484e1;
      At(e.C, 2, 7) = -0.3981;
      At(e.C, 2, 8) = -0.5113;
      At(e.C, 2, 9) = -0.57865e1;
      At(e.C, 3, 12) = 1.0;
      At(e.C, 4, 13) = 1.0;
      e.W = Diagonal({0.5, 5.0, 0.5, 5.0});
      e.Q = detail::Gram(e.C, e.W);
      e.R = Diagonal({400.0, 700.0});
      break;
    case 13: {
      e = Start(1, 13, "Power plant model, Katayama et al., 1985");
      const DataFile d = detail::LoadData("darex_1_13.dat");
      // The 20-state plant with six integrators of the tracking error appended.
      e.A = MatrixXd::Zero(26, 26);
      e.B = MatrixXd::Zero(26, 6);
      e.C = MatrixXd::Zero(12, 26);
      e.A.topLeftCorner(20, 20) = d.Get("A_plant");
      e.B.topRows(20) = d.Get("B_plant");
      e.C.topLeftCorner(6, 20) = d.Get("C_plant");
      for (int i = 1; i <= 6; ++i) {
        At(e.A, 20 + i, 20 + i) = 1.0;
        At(e.C, 6 + i, 20 + i) = 1.0;
      }
      e.A.block(20, 0, 6, 20) = -d.Get("C_plant");
      e.W = MatrixXd::Zero(12, 12);
      e.W.diagonal().tail(6) = d.Get("q0_diagonal_7_to_12");
      e.Q = detail::Gram(e.C, e.W);
      e.R = MatrixXd::Zero(6, 6);
      e.R.diagonal() = d.Get("r_diagonal");
      break;
    }
    default:
      Reject(id, "group 1 has examples 1 to 13");
  }
  detail::Label(e, {}, {}, true);
  return e;
}

BenchmarkExample Group2(int number, const ExampleParameters& p) {
  const std::string id = "2." + std::to_string(number);
  if (p.size != 0) Reject(id, "has a fixed size");
  switch (number) {
    case 1: {  // R = r
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {1e6});
      const double r = v[0];
      BenchmarkExample e = Start(2, 1, "Laub 1979, Ex. 2: uncontrollable-unobservable data");
      e.A = (MatrixXd(2, 2) << 4.0, 3.0, -4.5, -3.5).finished();
      e.B = (MatrixXd(2, 1) << 1.0, -1.0).finished();
      e.R = MatrixXd::Constant(1, 1, r);
      e.Q = (MatrixXd(2, 2) << 9.0, 6.0, 6.0, 4.0).finished();
      e.C = MatrixXd::Identity(2, 2);
      e.W = e.Q;
      e.exact_solution = (1.0 + std::sqrt(1.0 + 4.0 * r)) / 2.0 * e.Q;
      if (!(r > 0.0)) {
        e.expected = ExpectedOutcome::kNoStabilisingSolution;
        e.expectation = "the closed form needs r > 0";
        e.exact_solution.reset();
      }
      detail::Label(e, {"r"}, v, p.values.empty());
      return e;
    }
    case 2: {  // increasingly ill-conditioned R as epsilon -> infinity
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {1e6});
      const double eps = v[0];
      if (eps == 0.0) Reject(id, "epsilon must be nonzero");
      BenchmarkExample e = Start(2, 2, "Laub 1979, Ex. 3: increasingly ill-conditioned R-matrix");
      e.A = Diagonal({0.9512, 0.9048});
      e.B = (MatrixXd(2, 2) << 4.877, 4.877, -1.1895, 3.569).finished();
      e.R = Diagonal({1.0 / (3.0 * eps), 3.0 * eps});
      e.Q = Diagonal({0.005, 0.02});
      e.C = MatrixXd::Identity(2, 2);
      e.W = e.Q;
      detail::Label(e, {"epsilon"}, v, p.values.empty());
      return e;
    }
    case 3: {  // increasingly badly scaled as epsilon -> infinity
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {1e6});
      const double eps = v[0];
      BenchmarkExample e = Start(2, 3, "increasingly bad scaled system as eps -> oo");
      e.A = (MatrixXd(2, 2) << 0.0, eps, 0.0, 0.0).finished();
      e.B = (MatrixXd(2, 1) << 0.0, 1.0).finished();
      e.Q = e.C = e.W = MatrixXd::Identity(2, 2);
      e.R = MatrixXd::Identity(1, 1);
      e.exact_solution = Diagonal({1.0, 1.0 + eps * eps});
      detail::Label(e, {"epsilon"}, v, p.values.empty());
      return e;
    }
    case 4: {  // Petkov et al. 1989: increasingly bad scaling as epsilon -> infinity
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {1e6});
      const double eps = v[0];
      BenchmarkExample e = Start(2, 4, "Petkov et. al. 1989 : increasingly bad scaling as eps -> oo");
      const MatrixXd V = detail::HouseholderV();
      e.A = V * Diagonal({0.0, 1.0, 3.0}) * V;
      e.B = MatrixXd::Identity(3, 3);
      e.R = eps * MatrixXd::Identity(3, 3);
      e.C = V;
      e.W = eps * MatrixXd::Identity(3, 3);
      e.Q = detail::Gram(e.C, e.W);
      e.exact_solution = V *
                         Diagonal({eps, eps * (1.0 + std::sqrt(5.0)) / 2.0,
                                   eps * (9.0 + std::sqrt(85.0)) / 2.0}) *
                         V;
      detail::Label(e, {"epsilon"}, v, p.values.empty());
      return e;
    }
    case 5: {  // Pappas et al. 1980: process control of a paper machine
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {1e8, 1.0, 1.0, 0.25});
      const double tau = v[0], D = v[1], K = v[2], r = v[3];
      if (tau == 0.0) Reject(id, "tau must be nonzero");
      const double t = D / tau, beta = K * t, alpha = 1.0 - t;
      if (beta == 0.0) Reject(id, "beta = K D / tau must be nonzero");
      BenchmarkExample e = Start(2, 5, "Pappas et al. 1980: process control of paper machine");
      e.A = MatrixXd::Zero(4, 4);
      e.A(0, 0) = alpha;
      e.A.block(1, 0, 3, 3) = MatrixXd::Identity(3, 3);
      e.B = MatrixXd::Zero(4, 1);
      e.B(0, 0) = beta;
      e.C = MatrixXd::Zero(1, 4);
      e.C(0, 3) = 1.0;
      e.W = MatrixXd::Identity(1, 1);
      e.Q = detail::Gram(e.C, e.W);
      e.R = MatrixXd::Constant(1, 1, r);
      MatrixXd X = MatrixXd::Identity(4, 4);
      const double b2 = beta * beta;
      const double c = r * (alpha + 1.0) * (alpha - 1.0) + b2;
      X(0, 0) = (c + std::sqrt(c * c + 4.0 * b2 * r)) / 2.0 / b2;
      e.exact_solution = X;
      // The closed-loop margin is sqrt(5)/tau to first order in 1/tau for D = K = 1, r = 1/4
      // (the closed form and its check: DarexValidation.Example25MarginIsSqrtFiveOverTau). The
      // symplectic eigenvalues 1 -+ margin are that close to a double (defective) eigenvalue at
      // z = 1, whose rounding moves it by about sqrt(eps) = 1.5e-8: a margin below that
      // (tau >= 1e9) is not resolvable.
      if (D == 1.0 && K == 1.0 && r == 0.25 && tau >= 1e9) {
        e.expected = ExpectedOutcome::kBeyondDoublePrecision;
        e.expectation = "closed-loop margin sqrt(5)/tau = " +
                        detail::ParameterText(std::sqrt(5.0) / tau) +
                        " is below the rounding radius of the nearly defective pair at z = 1";
      }
      detail::Label(e, {"tau", "D", "K", "r"}, v, p.values.empty());
      return e;
    }
    default:
      Reject(id, "group 2 has examples 1 to 5");
  }
}

BenchmarkExample Group4(int number, const ExampleParameters& p) {
  const std::string id = "4." + std::to_string(number);
  if (number != 1) Reject(id, "group 4 has example 1 only");
  const auto v = detail::ParametersOrDefaults(kFunction, id, p, {1.0});
  const int n = p.size == 0 ? 100 : p.size;
  if (n < 2) Reject(id, "needs n >= 2");
  BenchmarkExample e = Start(4, 1, "Pappas et al. 1980, Ex. 3");
  e.A = MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) e.A(i, i + 1) = 1.0;
  e.B = MatrixXd::Zero(n, 1);
  e.B(n - 1, 0) = 1.0;
  e.Q = e.C = e.W = MatrixXd::Identity(n, n);
  e.R = MatrixXd::Constant(1, 1, v[0]);
  MatrixXd X = MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) X(i, i) = i + 1.0;
  e.exact_solution = X;
  detail::Label(e, {"r"}, v, p.values.empty() && p.size == 0, "n = " + std::to_string(n));
  return e;
}

}  // namespace

BenchmarkExample MakeDarex(int group, int number, const ExampleParameters& parameters) {
  switch (group) {
    case 1: return Group1(number, parameters);
    case 2: return Group2(number, parameters);
    case 4: return Group4(number, parameters);
    default:
      throw std::invalid_argument(std::string(kFunction) + ": group " + std::to_string(group) +
                                  " does not exist (DAREX has groups 1, 2 and 4)");
  }
}

std::vector<BenchmarkExample> DarexDefaults() {
  std::vector<BenchmarkExample> out;
  for (int k = 1; k <= 13; ++k) out.push_back(MakeDarex(1, k));
  for (int k = 1; k <= 5; ++k) out.push_back(MakeDarex(2, k));
  out.push_back(MakeDarex(4, 1));
  return out;
}

std::vector<BenchmarkExample> DarexValidationSet() {
  std::vector<BenchmarkExample> out = DarexDefaults();
  auto add = [&](int g, int k, ExampleParameters p) { out.push_back(MakeDarex(g, k, p)); };
  add(2, 1, {{1e-6}, 0});
  add(2, 1, {{1.0}, 0});
  add(2, 2, {{1e8}, 0});  // towards a singular R
  add(2, 3, {{1e8}, 0});  // towards a badly scaled system
  add(2, 4, {{1e9}, 0});
  add(2, 4, {{1e-6}, 0});
  add(2, 5, {{1e6, 1.0, 1.0, 0.25}, 0});
  add(2, 5, {{1e10, 1.0, 1.0, 0.25}, 0});  // beyond double precision
  add(4, 1, {{}, 10});
  add(4, 1, {{}, 200});
  add(4, 1, {{1e-6}, 0});
  return out;
}

}  // namespace galata::riccati

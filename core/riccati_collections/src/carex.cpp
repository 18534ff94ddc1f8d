#include "galata/riccati_collections/carex.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "carex_groups.hpp"
#include "example_support.hpp"

// Every definition below follows SLICOT BB01AD (CAREX version 2.0, Abels & Benner, SLICOT
// Working Note 1999-14): matrices, default parameters and the closed-form solutions it
// provides (1.1, 1.2, 2.1, 2.3-2.6, 3.2). Comments name the note's source of each example.

namespace galata::riccati {

namespace detail {

BenchmarkExample Start(int group, int number, const std::string& title) {
  return StartExample(Collection::kCarex, group, number, title);
}

void Reject(const std::string& id, const std::string& why) { RejectExample(kCarexFunction, id, why); }

void NoParameters(const std::string& id, const ExampleParameters& p) {
  if (!p.values.empty() || p.size != 0) Reject(id, "takes no parameters");
}

}  // namespace detail

namespace {

using detail::At;
using Eigen::MatrixXd;

using detail::kCarexFunction;
using detail::NoParameters;
using detail::Reject;
using detail::Start;
constexpr const char* kFunction = kCarexFunction;

BenchmarkExample Group1(int number, const ExampleParameters& p) {
  const std::string id = "1." + std::to_string(number);
  NoParameters(id, p);
  switch (number) {
    case 1: {
      BenchmarkExample e = Start(1, 1, "Laub 1979, Ex. 1");
      e.A = MatrixXd::Zero(2, 2);
      e.A(0, 1) = 1.0;
      e.B = MatrixXd::Zero(2, 1);
      e.B(1, 0) = 1.0;
      e.R = MatrixXd::Identity(1, 1);
      e.Q = MatrixXd::Zero(2, 2);
      e.Q(0, 0) = 1.0;
      e.Q(1, 1) = 2.0;
      e.C = MatrixXd::Identity(2, 2);
      e.W = e.Q;
      e.exact_solution = (MatrixXd(2, 2) << 2.0, 1.0, 1.0, 2.0).finished();
      detail::Label(e, {}, {}, true);
      return e;
    }
    case 2: {
      BenchmarkExample e = Start(1, 2, "Laub 1979, Ex. 2: uncontrollable-unobservable data");
      e.A = (MatrixXd(2, 2) << 4.0, 3.0, -4.5, -3.5).finished();
      e.B = (MatrixXd(2, 1) << 1.0, -1.0).finished();
      e.R = MatrixXd::Identity(1, 1);
      e.Q = (MatrixXd(2, 2) << 9.0, 6.0, 6.0, 4.0).finished();
      e.C = MatrixXd::Identity(2, 2);
      e.W = e.Q;
      e.exact_solution = (1.0 + std::sqrt(2.0)) * e.Q;
      detail::Label(e, {}, {}, true);
      return e;
    }
    case 3:
    case 4: {
      const bool aircraft = number == 3;
      BenchmarkExample e = Start(1, number, aircraft
                                                ? "Beale/Shafai 1989: model of L-1011 aircraft"
                                                : "Bhattacharyya et al. 1983: binary distillation column");
      const DataFile d = detail::LoadData(aircraft ? "carex_1_3.dat" : "carex_1_4.dat");
      e.A = d.Get("A");
      e.B = d.Get("B");
      e.Q = detail::SymmetricFromLower(d.Get("Q"));
      e.R = MatrixXd::Identity(e.m(), e.m());
      e.C = MatrixXd::Identity(e.n(), e.n());
      e.W = e.Q;
      detail::Label(e, {}, {}, true);
      return e;
    }
    case 5: {
      BenchmarkExample e = Start(1, 5, "Patnaik et al. 1980: tubular ammonia reactor");
      const DataFile d = detail::LoadData("carex_1_5.dat");
      e.A = d.Get("A");
      e.B = d.Get("B");
      e.Q = MatrixXd::Identity(e.n(), e.n());
      e.R = MatrixXd::Identity(e.m(), e.m());
      e.C = MatrixXd::Identity(e.n(), e.n());
      e.W = e.Q;
      detail::Label(e, {}, {}, true);
      return e;
    }
    case 6: {
      BenchmarkExample e = Start(1, 6, "Davison/Gesing 1978: J-100 jet engine");
      const DataFile d = detail::LoadData("carex_1_6.dat");
      e.A = d.Get("A");
      e.B = d.Get("B");
      e.C = d.Get("C");
      e.W = MatrixXd::Identity(e.C.rows(), e.C.rows());
      e.Q = detail::Gram(e.C, e.W);
      e.R = MatrixXd::Identity(e.m(), e.m());
      detail::Label(e, {}, {}, true);
      return e;
    }
    default:
      Reject(id, "group 1 has examples 1 to 6");
  }
}

BenchmarkExample Group2(int number, const ExampleParameters& p) {
  const std::string id = "2." + std::to_string(number);
  if (p.size != 0 && number != 9) Reject(id, "has a fixed size");
  switch (number) {
    case 1: {  // (A, B) unstabilisable as epsilon -> 0
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {1e-6});
      const double eps = v[0];
      BenchmarkExample e = Start(2, 1, "Arnold/Laub 1984, Ex. 1: (A,B) unstabilizable as EPS -> 0");
      e.A = (MatrixXd(2, 2) << 1.0, 0.0, 0.0, -2.0).finished();
      e.B = (MatrixXd(2, 1) << eps, 0.0).finished();
      e.R = MatrixXd::Identity(1, 1);
      e.C = (MatrixXd(1, 2) << 1.0, 1.0).finished();
      e.W = MatrixXd::Identity(1, 1);
      e.Q = detail::Gram(e.C, e.W);
      if (eps == 0.0) {
        // BB01AD refuses epsilon = 0 (its closed form divides by it); galata generates the
        // limit the example is named for: B = 0 leaves the unstable mode +1 uncontrollable.
        e.expected = ExpectedOutcome::kNoStabilisingSolution;
        e.expected_status = RiccatiStatus::kNotStabilisable;
        e.expectation = "B = 0: the unstable mode +1 of A is uncontrollable";
      } else {
        const double t = std::hypot(1.0, eps);
        MatrixXd X(2, 2);
        X(0, 0) = (1.0 + t) / eps / eps;
        X(1, 0) = X(0, 1) = 1.0 / (2.0 + t);
        const double tt = eps * X(0, 1);
        X(1, 1) = (1.0 - tt) * (1.0 + tt) / 4.0;
        e.exact_solution = X;
      }
      detail::Label(e, {"epsilon"}, v, p.values.empty());
      return e;
    }
    case 2: {  // R singular as epsilon -> 0
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {1e-8});
      const double eps = v[0];
      BenchmarkExample e = Start(2, 2,
          "Arnold/Laub 1984, Ex. 3: control weighting matrix singular as EPS -> 0");
      e.A = (MatrixXd(2, 2) << -0.1, 0.0, 0.0, -0.02).finished();
      e.B = (MatrixXd(2, 2) << 0.1, 0.0, 0.001, 0.01).finished();
      e.R = (MatrixXd(2, 2) << 1.0 + eps, 1.0, 1.0, 1.0).finished();
      e.C = (MatrixXd(1, 2) << 10.0, 100.0).finished();
      e.W = MatrixXd::Identity(1, 1);
      e.Q = detail::Gram(e.C, e.W);
      if (eps <= 0.0) {
        e.expected = ExpectedOutcome::kNoStabilisingSolution;
        e.expected_status = eps == 0.0 ? RiccatiStatus::kSingularR : RiccatiStatus::kIndefiniteR;
        e.expectation = eps == 0.0 ? "R = [1 1; 1 1] is singular"
                                   : "R is indefinite for epsilon < 0";
      }
      detail::Label(e, {"epsilon"}, v, p.values.empty());
      return e;
    }
    case 3: {  // ARE ill conditioned as epsilon -> infinity
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {1e7});
      const double eps = v[0];
      if (eps == 0.0) Reject(id, "epsilon must be nonzero");
      BenchmarkExample e = Start(2, 3, "Kenney/Laub/Wette 1989, Ex. 2: ARE ill conditioned for EPS -> oo");
      e.A = (MatrixXd(2, 2) << 0.0, eps, 0.0, 0.0).finished();
      e.B = (MatrixXd(2, 1) << 0.0, 1.0).finished();
      e.R = MatrixXd::Identity(1, 1);
      e.C = MatrixXd::Identity(2, 2);
      e.W = MatrixXd::Identity(2, 2);
      e.Q = MatrixXd::Identity(2, 2);
      const double t = std::sqrt(1.0 + 2.0 * eps);
      e.exact_solution = (MatrixXd(2, 2) << t / eps, 1.0, 1.0, t).finished();
      detail::Label(e, {"epsilon"}, v, p.values.empty());
      return e;
    }
    case 4: {  // ill-conditioned Hamiltonian as epsilon -> 0
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {1e-6});
      const double eps = v[0];
      BenchmarkExample e = Start(2, 4, "Bai/Qian 1994: ill-conditioned Hamiltonian for EPS -> 0");
      const double t = eps + 1.0;
      e.A = (MatrixXd(2, 2) << t, 1.0, 1.0, t).finished();
      e.B = MatrixXd::Identity(2, 2);
      e.R = MatrixXd::Identity(2, 2);
      e.Q = (MatrixXd(2, 2) << eps * eps, 0.0, 0.0, eps * eps).finished();
      e.C = MatrixXd::Identity(2, 2);
      e.W = e.Q;
      MatrixXd X(2, 2);
      X(0, 0) = (2.0 * t + std::sqrt(2.0) * (std::sqrt(t * t + 1.0) + eps)) / 2.0;
      X(1, 1) = X(0, 0);
      if (X(0, 0) - t == 0.0) Reject(id, "X(1,1) - (epsilon + 1) = 0: division by zero");
      X(1, 0) = X(0, 1) = X(0, 0) / (X(0, 0) - t);
      e.exact_solution = X;
      detail::Label(e, {"epsilon"}, v, p.values.empty());
      return e;
    }
    case 5: {  // H-infinity-like: Hamiltonian eigenvalues +-epsilon +-i
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {0.0});
      const double eps = v[0];
      BenchmarkExample e = Start(2, 5, "Laub 1992: H-infinity problem, eigenvalues +/- EPS +/- i");
      e.A = (MatrixXd(2, 2) << 3.0 - eps, 1.0, 4.0, 2.0 - eps).finished();
      e.B = (MatrixXd(2, 1) << 1.0, 1.0).finished();
      e.R = MatrixXd::Identity(1, 1);
      e.Q = (MatrixXd(2, 2) << 4.0 * eps - 11.0, 2.0 * eps - 5.0, 2.0 * eps - 5.0,
             2.0 * eps - 2.0).finished();
      e.C = MatrixXd::Identity(2, 2);
      e.W = e.Q;
      // X = [2 1; 1 1] solves the equation for every epsilon; its closed loop
      // A - BB'X = [0 -1; 1 0] - epsilon I has eigenvalues -epsilon +- i, so it is the
      // stabilising solution exactly when epsilon > 0.
      e.exact_solution = (MatrixXd(2, 2) << 2.0, 1.0, 1.0, 1.0).finished();
      if (!(eps > 0.0)) {
        e.expected = ExpectedOutcome::kNoStabilisingSolution;
        if (eps == 0.0) e.expected_status = RiccatiStatus::kEigenvaluesOnBoundary;
        e.expectation = eps == 0.0
                            ? "the Hamiltonian has the double eigenvalues +-i on the imaginary "
                              "axis: no stabilising solution"
                            : "the closed loop of X = [2 1; 1 1] has eigenvalues -epsilon +- i";
      }
      detail::Label(e, {"epsilon"}, v, p.values.empty());
      return e;
    }
    case 6: {  // increasingly badly scaled Hamiltonian as epsilon -> infinity
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {1e7});
      const double eps = v[0];
      if (eps == 0.0) Reject(id, "epsilon must be nonzero");
      BenchmarkExample e = Start(2, 6,
          "Petkov et al. 1987: increasingly badly scaled Hamiltonian as EPS -> oo");
      const MatrixXd V = detail::HouseholderV();
      MatrixXd D = MatrixXd::Zero(3, 3);
      D.diagonal() << eps, 2.0 * eps, 3.0 * eps;
      e.A = V * D * V;
      e.B = MatrixXd::Identity(3, 3);
      e.R = eps * MatrixXd::Identity(3, 3);
      e.C = V;
      e.W = MatrixXd::Zero(3, 3);
      e.W.diagonal() << 1.0 / eps, 1.0, eps;
      e.Q = detail::Gram(e.C, e.W);
      const double t = eps * eps;
      MatrixXd X = MatrixXd::Zero(3, 3);
      X(0, 0) = t + std::sqrt(t * t + 1.0);
      X(1, 1) = 2.0 * t + std::sqrt(4.0 * t * t + eps);
      X(2, 2) = 3.0 * t + eps * std::sqrt(9.0 * t + 1.0);
      e.exact_solution = V * X * V;
      detail::Label(e, {"epsilon"}, v, p.values.empty());
      return e;
    }
    case 7: {  // singularly perturbed: magnetic tape drive
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {1e-6});
      const double eps = v[0];
      if (eps == 0.0) Reject(id, "epsilon must be nonzero");
      BenchmarkExample e = Start(2, 7, "Chow/Kokotovic 1976: magnetic tape control system");
      e.A = MatrixXd::Zero(4, 4);
      At(e.A, 1, 2) = 0.4;
      At(e.A, 2, 3) = 0.345;
      At(e.A, 3, 2) = -0.524 / eps;
      At(e.A, 3, 3) = -0.465 / eps;
      At(e.A, 3, 4) = 0.262 / eps;
      At(e.A, 4, 4) = -1.0 / eps;
      e.B = MatrixXd::Zero(4, 1);
      At(e.B, 4, 1) = 1.0 / eps;
      e.C = MatrixXd::Zero(2, 4);
      At(e.C, 1, 1) = 1.0;
      At(e.C, 2, 3) = 1.0;
      e.W = MatrixXd::Identity(2, 2);
      e.Q = detail::Gram(e.C, e.W);
      e.R = MatrixXd::Identity(1, 1);
      detail::Label(e, {"epsilon"}, v, p.values.empty());
      return e;
    }
    case 8: {  // poor separation of the closed-loop spectrum as epsilon -> 0
      const auto v = detail::ParametersOrDefaults(kFunction, id, p, {1e-6});
      const double eps = v[0];
      BenchmarkExample e = Start(2, 8, "Arnold/Laub 1984, Ex. 2: poor sep. of closed-loop spectrum as EPS -> 0");
      e.A = (MatrixXd(4, 4) << -eps, 1.0, 0.0, 0.0, -1.0, -eps, 0.0, 0.0, 0.0, 0.0, eps, 1.0,
             0.0, 0.0, -1.0, eps).finished();
      e.B = MatrixXd::Ones(4, 1);
      e.C = MatrixXd::Ones(1, 4);
      e.W = MatrixXd::Identity(1, 1);
      e.Q = detail::Gram(e.C, e.W);
      e.R = MatrixXd::Identity(1, 1);
      // The closed-loop margin of the stabilising solution is epsilon^2 / 2 (measured by
      // CarexValidation.Example28MarginIsHalfEpsilonSquared); below about 1e-14 it is smaller
      // than the rounding radius of the eigenvalues near +-i.
      if (eps * eps / 2.0 < 1e-14) {
        e.expected = ExpectedOutcome::kBeyondDoublePrecision;
        e.expectation = "closed-loop margin epsilon^2/2 = " + detail::ParameterText(eps * eps / 2.0) +
                        " is below the rounding radius of eigenvalues of modulus 1";
      }
      detail::Label(e, {"epsilon"}, v, p.values.empty());
      return e;
    }
    case 9: {  // Boeing B-767 at flutter condition, LQR (size 1, default) or Kalman (size 2)
      if (!p.values.empty()) Reject(id, "takes no real parameters (size 1: LQR, 2: Kalman filter)");
      const bool kalman = p.size == 2;
      if (p.size != 0 && p.size != 1 && p.size != 2) Reject(id, "size must be 1 (LQR) or 2 (Kalman)");
      BenchmarkExample e = Start(2, 9,
          "IFAC Benchmark Problem #90-06: LQG design for modified Boing B-767 at flutter condition");
      const DataFile d = detail::LoadData(kalman ? "carex_2_9_kalman.dat" : "carex_2_9_lqr.dat");
      e.A = d.Get("A");
      At(e.A, 29, 29) = -5.301;
      if (!kalman) {
        e.B = MatrixXd::Zero(55, 2);
        At(e.B, 48, 1) = 0.8e6;
        At(e.B, 51, 2) = 0.8e6;
        e.R = MatrixXd::Zero(2, 2);
        e.R.diagonal() << 0.3647e3, 0.1459e2;
        e.C = MatrixXd::Zero(10, 55);
        e.C.topLeftCorner(6, 45) = d.Get("C_rows_1_to_6");
        At(e.C, 7, 47) = 1.0;
        At(e.C, 8, 46) = 1.0;
        At(e.C, 9, 50) = 1.0;
        At(e.C, 10, 49) = 1.0;
        e.W = MatrixXd::Zero(10, 10);
        At(e.W, 2, 2) = 0.376e-13;
        At(e.W, 3, 3) = 0.120e-12;
        At(e.W, 6, 6) = 0.245e-11;
      } else {
        e.B = d.Get("B");
        e.R = MatrixXd::Zero(2, 2);
        e.R.diagonal() << 0.685e-5, 0.373e3;
        e.C = MatrixXd::Zero(3, 55);
        At(e.C, 1, 52) = 0.3713;
        At(e.C, 1, 53) = 0.1245e1;
        At(e.C, 2, 48) = 0.8e6;
        At(e.C, 2, 54) = 1.0;
        At(e.C, 3, 51) = 0.8e6;
        At(e.C, 3, 55) = 1.0;
        e.W = MatrixXd::Zero(3, 3);
        e.W.diagonal() << 0.28224e5, 0.2742e-4, 0.6854e-3;
      }
      e.Q = detail::Gram(e.C, e.W);
      detail::Label(e, {}, {}, !kalman, kalman ? "Kalman filter" : "");
      if (!kalman) e.label = "CAREX 2.9 (optimal state feedback, default)";
      return e;
    }
    default:
      Reject(id, "group 2 has examples 1 to 9");
  }
}

BenchmarkExample Group3(int number, const ExampleParameters& p) {
  const std::string id = "3." + std::to_string(number);
  if (!p.values.empty()) Reject(id, "takes only a size");
  switch (number) {
    case 1: {  // string of l high-speed vehicles, n = 2l - 1
      const int l = p.size == 0 ? 20 : p.size;
      if (l < 2) Reject(id, "needs at least 2 vehicles");
      BenchmarkExample e = Start(3, 1, "Laub 1979, Ex. 4: string of high speed vehicles");
      const int n = 2 * l - 1;
      e.A = MatrixXd::Zero(n, n);
      e.B = MatrixXd::Zero(n, l);
      e.C = MatrixXd::Zero(l - 1, n);
      for (int i = 1; i <= n; ++i) {
        if (i % 2 == 1) {
          At(e.A, i, i) = -1.0;
          At(e.B, i, (i + 1) / 2) = 1.0;
        } else {
          At(e.A, i, i - 1) = 1.0;
          At(e.A, i, i + 1) = -1.0;
          At(e.C, i / 2, i) = 1.0;
        }
      }
      e.W = 10.0 * MatrixXd::Identity(l - 1, l - 1);
      e.Q = detail::Gram(e.C, e.W);
      e.R = MatrixXd::Identity(l, l);
      detail::Label(e, {"l"}, {static_cast<double>(l)}, p.size == 0, "n = " + std::to_string(n));
      return e;
    }
    case 2: {  // circulant matrices, closed-form circulant solution
      const int n = p.size == 0 ? 64 : p.size;
      if (n < 3) Reject(id, "needs n >= 3");
      BenchmarkExample e = Start(3, 2, "Laub 1979, Ex. 5: circulant matrices");
      e.A = -2.0 * MatrixXd::Identity(n, n);
      for (int i = 0; i + 1 < n; ++i) e.A(i, i + 1) = e.A(i + 1, i) = 1.0;
      e.A(0, n - 1) = e.A(n - 1, 0) = 1.0;
      e.B = e.C = e.W = e.Q = MatrixXd::Identity(n, n);
      e.R = MatrixXd::Identity(n, n);
      // A = F diag(-2 + 2 cos(2 pi k / n)) F*, so X is circulant with the eigenvalues
      // x_k = lambda_k + sqrt(lambda_k^2 + 1) of the scalar equations 2 lambda x - x^2 + 1 = 0.
      // Evaluated in long double so that the reference is exact to the last bit of double.
      using Long = long double;
      const Long w = 2.0L * std::numbers::pi_v<Long> / n;
      std::vector<Long> c(n), x(n);
      for (int i = 0; i < n; ++i) {
        c[i] = std::cos(w * i);
        x[i] = -2.0L + 2.0L * c[i] + std::sqrt(5.0L + 4.0L * c[i] * (c[i] - 2.0L));
      }
      std::vector<Long> first(n);
      for (int j = 0; j < n; ++j) {
        Long sum = 0.0L;
        for (int i = 0; i < n; ++i) sum += x[i] * std::cos(w * static_cast<Long>((i * j) % n));
        first[j] = sum / n;
      }
      MatrixXd X(n, n);
      for (int r = 0; r < n; ++r)
        for (int col = 0; col < n; ++col)
          X(r, col) = static_cast<double>(first[((r - col) % n + n) % n]);
      e.exact_solution = X;
      detail::Label(e, {"n"}, {static_cast<double>(n)}, p.size == 0);
      return e;
    }
    default:
      Reject(id, "group 3 has examples 1 and 2");
  }
}

}  // namespace

BenchmarkExample MakeCarex(int group, int number, const ExampleParameters& parameters) {
  switch (group) {
    case 1: return Group1(number, parameters);
    case 2: return Group2(number, parameters);
    case 3: return Group3(number, parameters);
    case 4: return detail::CarexGroup4(number, parameters);
    default:
      throw std::invalid_argument(std::string(kFunction) + ": group " + std::to_string(group) +
                                  " does not exist (CAREX has groups 1 to 4)");
  }
}

std::vector<BenchmarkExample> CarexDefaults() {
  std::vector<BenchmarkExample> out;
  const int counts[] = {6, 9, 2, 4};
  for (int g = 1; g <= 4; ++g)
    for (int k = 1; k <= counts[g - 1]; ++k) out.push_back(MakeCarex(g, k));
  return out;
}

std::vector<BenchmarkExample> CarexValidationSet() {
  std::vector<BenchmarkExample> out = CarexDefaults();
  auto add = [&](int g, int k, ExampleParameters p) { out.push_back(MakeCarex(g, k, p)); };
  // Along the limits the collection names, beyond the defaults.
  add(2, 1, {{1e-8}, 0});   // towards an unstabilisable pair
  add(2, 1, {{0.0}, 0});    // the unstabilisable limit
  add(2, 2, {{1e-12}, 0});  // towards a singular R
  add(2, 2, {{0.0}, 0});    // the singular limit
  add(2, 3, {{1e9}, 0});    // towards an ill-conditioned equation
  add(2, 4, {{1e-8}, 0});   // towards an ill-conditioned Hamiltonian
  add(2, 5, {{1e-6}, 0});   // stabilising, Hamiltonian eigenvalues 1e-6 from the axis
  add(2, 5, {{1.0}, 0});
  add(2, 6, {{1e9}, 0});    // towards a badly scaled Hamiltonian
  add(2, 7, {{1e-8}, 0});
  add(2, 8, {{1e-5}, 0});   // closed-loop margin 5e-11
  add(2, 8, {{1e-8}, 0});   // closed-loop margin 5e-17: beyond double precision
  add(2, 9, {{}, 2});       // the Kalman filter equation of the B-767
  add(3, 1, {{}, 5});
  add(3, 1, {{}, 50});
  add(3, 2, {{}, 8});
  add(3, 2, {{}, 128});
  add(4, 1, {{}, 25});
  add(4, 1, {{}, 60});      // beyond double precision
  add(4, 1, {{1.0, 1e-6}, 0});
  add(4, 2, {{}, 20});
  add(4, 2, {{}, 50});
  add(4, 3, {{}, 10});
  return out;
}

}  // namespace galata::riccati

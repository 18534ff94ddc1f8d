#include "galata/riccati/residual.hpp"

#include <algorithm>
#include <climits>
#include <initializer_list>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "input_checks.hpp"
#include "power_of_two.hpp"
#include "scaled_residual.hpp"

namespace galata::riccati {

namespace detail {

namespace {

template <typename T>
using Mat = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

// F M^-1 F' for symmetric M (Cholesky when M > 0, else LU); false when M is singular.
template <typename T>
bool QuadraticTerm(const Mat<T>& F, const Mat<T>& M, Mat<T>& out) {
  Eigen::LLT<Mat<T>> llt(M);
  if (llt.info() == Eigen::Success) {
    const Mat<T> W = llt.matrixL().solve(F.transpose());
    out.noalias() = W.transpose() * W;
  } else {
    Eigen::PartialPivLU<Mat<T>> lu(M);
    if (!(lu.rcond() > T(0))) return false;
    out.noalias() = F * lu.solve(F.transpose());
  }
  out = (T(0.5) * (out + out.transpose())).eval();
  return out.allFinite();
}

template <typename T>
RiccatiResidual Finish(const Mat<T>& t1, const Mat<T>& t2, const Mat<T>& quadratic,
                       const Mat<T>& Q, ResidualPrecision precision) {
  RiccatiResidual r;
  Mat<T> res = t1 + t2 - quadratic + Q;
  res = (T(0.5) * (res + res.transpose())).eval();
  r.residual = res.template cast<double>();
  r.residual_norm = static_cast<double>(res.norm());
  r.terms_norm = static_cast<double>(t1.norm() + t2.norm() + quadratic.norm() + Q.norm());
  r.normalized = r.terms_norm > 0.0 ? r.residual_norm / r.terms_norm : 0.0;
  r.precision = precision;
  return r;
}

// Exponent arithmetic where INT_MIN stands for "zero matrix, no magnitude".
constexpr int kNone = INT_MIN;
int Sum(std::initializer_list<int> es) {
  long s = 0;
  for (int e : es) {
    if (e == kNone) return kNone;
    s += e;
  }
  return static_cast<int>(s);
}
int Max(std::initializer_list<int> es) {
  int m = kNone;
  for (int e : es) m = std::max(m, e);
  return m;
}
int Even(int e) { return e == kNone ? 0 : (e % 2 == 0 ? e : e + 1); }
// No scaling while every exponent (of the data and of the terms' estimated sizes) lies here:
// squares of such numbers and sums of n^2 of them stay far inside double's range.
bool InSafeRange(std::initializer_list<int> es) {
  for (int e : es)
    if (e != kNone && (e < -400 || e > 400)) return false;
  return true;
}

struct CareScaled {
  Eigen::MatrixXd A, B, Q, R, S, X;
  int exponent = 0, x_exponent = 0, a_exponent = 0;
};

// A'XE + E'XA - F R^-1 F' + Q with F = E'XB + S, divided by mu = alpha xi: X / xi, A / alpha,
// B tau, S tau / xi, R tau^2 mu / xi^2 (an even power of two, so that its Cholesky factor
// scales exactly), Q / mu.
CareScaled ScaleCare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& S, const Eigen::MatrixXd& E,
                     bool has_e, const Eigen::MatrixXd& X) {
  const int eA = Log2MaxAbs(A), eB = Log2MaxAbs(B), eQ = Log2MaxAbs(Q), eR = Log2MaxAbs(R),
            eS = Log2MaxAbs(S), eE = has_e ? Log2MaxAbs(E) : 0, eX = Log2MaxAbs(X);
  const int lin = Sum({eA, eX, eE});
  const int f = Max({Sum({eE, eX, eB}), eS});
  const int quad = (f == kNone || eR == kNone) ? kNone : 2 * f - eR;
  CareScaled s{A, B, Q, R, S, X};
  if (InSafeRange({eA, eB, eQ, eR, eS, eE, eX, lin, f, quad})) return s;
  const int top = Max({lin, quad, eQ});
  const int mu = Even(top), xi = Even(eX), tau = (2 * xi - mu - (eR == kNone ? 0 : eR)) / 2;
  s.X = Ldexp(X, -xi);
  s.A = Ldexp(A, -(mu - xi));
  s.B = Ldexp(B, tau);
  s.S = Ldexp(S, tau - xi);
  s.R = Ldexp(R, mu - 2 * xi + 2 * tau);
  s.Q = Ldexp(Q, -mu);
  s.exponent = mu;
  s.x_exponent = xi;
  s.a_exponent = mu - xi;
  return s;
}

template <typename T>
RiccatiResidual Care(const CareScaled& k, const Eigen::MatrixXd& E0, bool has_e,
                     ResidualPrecision precision) {
  const Mat<T> A = k.A.cast<T>(), B = k.B.cast<T>(), Q = k.Q.cast<T>(), R = k.R.cast<T>(),
               S = k.S.cast<T>(), X = k.X.cast<T>();
  const Mat<T> XE = has_e ? Mat<T>(X * E0.cast<T>()) : X;
  const Mat<T> t1 = A.transpose() * XE;          // A'XE
  const Mat<T> F = XE.transpose() * B + S;       // E'XB + S
  Mat<T> quadratic;
  if (!QuadraticTerm<T>(F, R, quadratic)) return RiccatiResidual{};
  return Finish<T>(t1, t1.transpose(), quadratic, Q, precision);
}

struct DareScaled {
  Eigen::MatrixXd A, B, Q, R, S, E, X;
  bool scaled = false;
  int exponent = 0, x_exponent = 0, a_exponent = 0;
};

// A'XA - E'XE - F M^-1 F' + Q with F = A'XB + S, M = R + B'XB, divided by mu = alpha^2 xi:
// X / xi, A / alpha, E / alpha, B / beta, S / (alpha xi beta), R / (xi beta^2) (M scales by
// the even power xi beta^2), Q / mu.
DareScaled ScaleDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& S, const Eigen::MatrixXd& E,
                     bool has_e, const Eigen::MatrixXd& X) {
  const int eA = Log2MaxAbs(A), eB = Log2MaxAbs(B), eQ = Log2MaxAbs(Q), eR = Log2MaxAbs(R),
            eS = Log2MaxAbs(S), eE = has_e ? Log2MaxAbs(E) : 0, eX = Log2MaxAbs(X);
  const int f = Max({Sum({eA, eX, eB}), eS});
  const int m = Max({eR, Sum({eB, eB, eX})});
  const int quad = (f == kNone || m == kNone) ? kNone : 2 * f - m;
  DareScaled s{A, B, Q, R, S, E, X};
  if (InSafeRange({eA, eB, eQ, eR, eS, eE, eX, Sum({eA, eA, eX}), Sum({eE, eE, eX}), f, m, quad}))
    return s;
  const int xi = Even(eX), alpha = Max({eA, eE}) == kNone ? 0 : Max({eA, eE}),
            beta = eB == kNone ? 0 : eB;
  s.scaled = true;
  s.X = Ldexp(X, -xi);
  s.A = Ldexp(A, -alpha);
  s.E = Ldexp(E, -alpha);
  s.B = Ldexp(B, -beta);
  s.S = Ldexp(S, -(alpha + xi + beta));
  s.R = Ldexp(R, -(xi + 2 * beta));
  s.Q = Ldexp(Q, -(2 * alpha + xi));
  s.exponent = 2 * alpha + xi;
  s.x_exponent = xi;
  s.a_exponent = alpha;
  return s;
}

template <typename T>
RiccatiResidual Dare(const DareScaled& k, bool has_e, ResidualPrecision precision) {
  const Mat<T> A = k.A.cast<T>(), B = k.B.cast<T>(), Q = k.Q.cast<T>(), R = k.R.cast<T>(),
               S = k.S.cast<T>(), X = k.X.cast<T>();
  const Mat<T> XA = X * A, XB = X * B;
  Mat<T> t1 = A.transpose() * XA;  // A'XA
  t1 = (T(0.5) * (t1 + t1.transpose())).eval();
  // E'XE; without E it is X (unscaled) or X / alpha^2 (E = I / alpha), exactly.
  Mat<T> t2 = has_e ? Mat<T>(-(k.E.cast<T>().transpose() * X * k.E.cast<T>()))
                    : Mat<T>(-Ldexp(k.X, -2 * k.a_exponent).cast<T>());
  t2 = (T(0.5) * (t2 + t2.transpose())).eval();
  const Mat<T> F = A.transpose() * XB + S;  // A'XB + S
  Mat<T> M = R + B.transpose() * XB;        // R + B'XB
  M = (T(0.5) * (M + M.transpose())).eval();
  Mat<T> quadratic;
  if (!QuadraticTerm<T>(F, M, quadratic)) return RiccatiResidual{};
  return Finish<T>(t1, t2, quadratic, Q, precision);
}

}  // namespace

ScaledResidual ScaledCareResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                  const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                  const Eigen::MatrixXd& S, const Eigen::MatrixXd& E, bool has_e,
                                  const Eigen::MatrixXd& X, ResidualPrecision precision) {
  const CareScaled k = ScaleCare(A, B, Q, R, S, E, has_e, X);
  ScaledResidual out;
  out.value = precision == ResidualPrecision::kDouble ? Care<double>(k, E, has_e, precision)
                                                      : Care<long double>(k, E, has_e, precision);
  out.exponent = k.exponent;
  out.x_exponent = k.x_exponent;
  out.a_exponent = k.a_exponent;
  return out;
}

ScaledResidual ScaledDareResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                  const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                  const Eigen::MatrixXd& S, const Eigen::MatrixXd& E, bool has_e,
                                  const Eigen::MatrixXd& X, ResidualPrecision precision) {
  const DareScaled k = ScaleDare(A, B, Q, R, S, E, has_e, X);
  ScaledResidual out;
  out.value = precision == ResidualPrecision::kDouble ? Dare<double>(k, has_e, precision)
                                                      : Dare<long double>(k, has_e, precision);
  out.exponent = k.exponent;
  out.x_exponent = k.x_exponent;
  out.a_exponent = k.a_exponent;
  return out;
}

RiccatiResidual ToCallerUnits(const ScaledResidual& r) {
  RiccatiResidual out = r.value;
  if (r.exponent == 0) return out;
  out.residual = Ldexp(out.residual, r.exponent);
  out.residual_norm = std::ldexp(out.residual_norm, r.exponent);
  out.terms_norm = std::ldexp(out.terms_norm, r.exponent);
  return out;
}

}  // namespace detail

namespace {

struct Checked {
  Eigen::MatrixXd S, E;  // S n x m (zero if absent), E n x n (identity if absent)
  bool has_e = false;
};

Checked Check(const char* function, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
              const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, const Eigen::MatrixXd& S,
              const Eigen::MatrixXd& E, const Eigen::MatrixXd& X) {
  detail::RequireSquare(function, "A", A);
  const Eigen::Index n = A.rows(), m = B.cols();
  detail::RequireSize(function, "B", B, n, m);
  detail::RequireSize(function, "Q", Q, n, n);
  detail::RequireSize(function, "R", R, m, m);
  detail::RequireSize(function, "X", X, n, n);
  Checked c;
  if (S.size() == 0) {
    c.S = Eigen::MatrixXd::Zero(n, m);
  } else {
    detail::RequireSize(function, "S", S, n, m);
    c.S = S;
  }
  if (E.size() == 0) {
    c.E = Eigen::MatrixXd::Identity(n, n);
  } else {
    detail::RequireSize(function, "E", E, n, n);
    c.E = E;
    c.has_e = true;
  }
  const char* names[] = {"A", "B", "Q", "R", "S", "E", "X"};
  const Eigen::MatrixXd* ms[] = {&A, &B, &Q, &R, &c.S, &c.E, &X};
  for (int i = 0; i < 7; ++i) detail::RequireFinite(function, names[i], *ms[i]);
  return c;
}

}  // namespace

const char* ToString(ResidualPrecision precision) {
  return precision == ResidualPrecision::kDouble ? "double" : "extended (long double)";
}

RiccatiResidual CareResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                             const Eigen::MatrixXd& S, const Eigen::MatrixXd& E,
                             const Eigen::MatrixXd& X, ResidualPrecision precision) {
  const Checked c = Check("CareResidual", A, B, Q, R, S, E, X);
  return detail::ToCallerUnits(
      detail::ScaledCareResidual(A, B, Q, R, c.S, c.E, c.has_e, X, precision));
}

RiccatiResidual DareResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                             const Eigen::MatrixXd& S, const Eigen::MatrixXd& E,
                             const Eigen::MatrixXd& X, ResidualPrecision precision) {
  const Checked c = Check("DareResidual", A, B, Q, R, S, E, X);
  return detail::ToCallerUnits(
      detail::ScaledDareResidual(A, B, Q, R, c.S, c.E, c.has_e, X, precision));
}

}  // namespace galata::riccati

#pragma once
// Forward-mode dual numbers: a value `a` and N directional derivatives `v`, so that code
// templated on the scalar type (models, problems) is differentiated exactly by evaluating it
// once per N input directions. galata owns this type so that a Program carries its own
// Jacobian route whatever solver consumes it (ADR 0006). The member names and the rules of
// each operation follow the usual dual-number algebra (v*v = 0); each derivative component
// depends only on the same component of the operands, so evaluating in chunks of N gives the
// same bits as evaluating all directions at once.
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace galata {

template <int N>
struct Dual {
  double a = 0.0;
  std::array<double, N> v{};

  Dual() = default;
  // A constant (all derivatives zero). Implicit, as a double is a constant dual number.
  Dual(double value) : a(value) {}  // NOLINT(google-explicit-constructor)
  // The k-th input direction: value x, derivative 1 in component k.
  Dual(double value, int k) : a(value) { v[k] = 1.0; }

  Dual& operator+=(const Dual& y) { return *this = *this + y; }
  Dual& operator-=(const Dual& y) { return *this = *this - y; }
  Dual& operator*=(const Dual& y) { return *this = *this * y; }
  Dual& operator/=(const Dual& y) { return *this = *this / y; }
  Dual& operator+=(double s) { a += s; return *this; }
  Dual& operator-=(double s) { a -= s; return *this; }
  Dual& operator*=(double s) { return *this = *this * s; }
  Dual& operator/=(double s) { return *this = *this / s; }

  // d = c * v, componentwise.
  static Dual Scaled(double value, double c, const std::array<double, N>& dv) {
    Dual r(value);
    for (int i = 0; i < N; ++i) r.v[i] = c * dv[i];
    return r;
  }

  friend Dual operator+(const Dual& f) { return f; }
  friend Dual operator-(const Dual& f) {
    Dual r(-f.a);
    for (int i = 0; i < N; ++i) r.v[i] = -f.v[i];
    return r;
  }
  friend Dual operator+(const Dual& f, const Dual& g) {
    Dual r(f.a + g.a);
    for (int i = 0; i < N; ++i) r.v[i] = f.v[i] + g.v[i];
    return r;
  }
  friend Dual operator-(const Dual& f, const Dual& g) {
    Dual r(f.a - g.a);
    for (int i = 0; i < N; ++i) r.v[i] = f.v[i] - g.v[i];
    return r;
  }
  friend Dual operator*(const Dual& f, const Dual& g) {
    Dual r(f.a * g.a);
    for (int i = 0; i < N; ++i) r.v[i] = f.a * g.v[i] + f.v[i] * g.a;
    return r;
  }
  friend Dual operator/(const Dual& f, const Dual& g) {
    const double g_inverse = 1.0 / g.a;
    const double q = f.a * g_inverse;
    Dual r(q);
    for (int i = 0; i < N; ++i) r.v[i] = (f.v[i] - q * g.v[i]) * g_inverse;
    return r;
  }
  friend Dual operator+(const Dual& f, double s) { Dual r = f; r.a = f.a + s; return r; }
  friend Dual operator+(double s, const Dual& f) { Dual r = f; r.a = f.a + s; return r; }
  friend Dual operator-(const Dual& f, double s) { Dual r = f; r.a = f.a - s; return r; }
  friend Dual operator-(double s, const Dual& f) { return Scaled(s - f.a, -1.0, f.v); }
  friend Dual operator*(const Dual& f, double s) {
    Dual r(f.a * s);
    for (int i = 0; i < N; ++i) r.v[i] = f.v[i] * s;
    return r;
  }
  friend Dual operator*(double s, const Dual& f) { return f * s; }
  friend Dual operator/(const Dual& f, double s) {
    const double s_inverse = 1.0 / s;
    return f * s_inverse;
  }
  friend Dual operator/(double s, const Dual& g) {
    const double c = -s / (g.a * g.a);
    Dual r(s / g.a);
    for (int i = 0; i < N; ++i) r.v[i] = g.v[i] * c;
    return r;
  }

  // Comparisons see the value only: a branch taken in the functor is the branch of the value.
  friend bool operator<(const Dual& f, const Dual& g) { return f.a < g.a; }
  friend bool operator>(const Dual& f, const Dual& g) { return f.a > g.a; }
  friend bool operator<=(const Dual& f, const Dual& g) { return f.a <= g.a; }
  friend bool operator>=(const Dual& f, const Dual& g) { return f.a >= g.a; }
  friend bool operator==(const Dual& f, const Dual& g) { return f.a == g.a; }
  friend bool operator!=(const Dual& f, const Dual& g) { return f.a != g.a; }
  friend bool operator<(const Dual& f, double s) { return f.a < s; }
  friend bool operator>(const Dual& f, double s) { return f.a > s; }
  friend bool operator<=(const Dual& f, double s) { return f.a <= s; }
  friend bool operator>=(const Dual& f, double s) { return f.a >= s; }
  friend bool operator==(const Dual& f, double s) { return f.a == s; }
  friend bool operator!=(const Dual& f, double s) { return f.a != s; }
  friend bool operator<(double s, const Dual& g) { return s < g.a; }
  friend bool operator>(double s, const Dual& g) { return s > g.a; }
  friend bool operator<=(double s, const Dual& g) { return s <= g.a; }
  friend bool operator>=(double s, const Dual& g) { return s >= g.a; }
  friend bool operator==(double s, const Dual& g) { return s == g.a; }
  friend bool operator!=(double s, const Dual& g) { return s != g.a; }

  // Elementary functions, found by argument-dependent lookup after `using std::sin;`.
  friend Dual abs(const Dual& f) { return Scaled(std::abs(f.a), std::copysign(1.0, f.a), f.v); }
  friend Dual fabs(const Dual& f) { return abs(f); }
  friend Dual sqrt(const Dual& f) {
    const double s = std::sqrt(f.a);
    return Scaled(s, 1.0 / (2.0 * s), f.v);
  }
  friend Dual exp(const Dual& f) {
    const double e = std::exp(f.a);
    return Scaled(e, e, f.v);
  }
  friend Dual log(const Dual& f) { return Scaled(std::log(f.a), 1.0 / f.a, f.v); }
  friend Dual sin(const Dual& f) { return Scaled(std::sin(f.a), std::cos(f.a), f.v); }
  friend Dual cos(const Dual& f) { return Scaled(std::cos(f.a), -std::sin(f.a), f.v); }
  friend Dual tan(const Dual& f) {
    const double t = std::tan(f.a);
    return Scaled(t, 1.0 + t * t, f.v);
  }
  friend Dual asin(const Dual& f) { return Scaled(std::asin(f.a), 1.0 / std::sqrt(1.0 - f.a * f.a), f.v); }
  friend Dual acos(const Dual& f) { return Scaled(std::acos(f.a), -1.0 / std::sqrt(1.0 - f.a * f.a), f.v); }
  friend Dual atan(const Dual& f) { return Scaled(std::atan(f.a), 1.0 / (1.0 + f.a * f.a), f.v); }
  friend Dual tanh(const Dual& f) {
    const double t = std::tanh(f.a);
    return Scaled(t, 1.0 - t * t, f.v);
  }
  // atan2(y, x): d = (x dy - y dx) / (x^2 + y^2).
  friend Dual atan2(const Dual& y, const Dual& x) {
    const double c = 1.0 / (x.a * x.a + y.a * y.a);
    Dual r(std::atan2(y.a, x.a));
    for (int i = 0; i < N; ++i) r.v[i] = c * (-y.a * x.v[i] + x.a * y.v[i]);
    return r;
  }
  friend Dual pow(const Dual& f, double g) { return Scaled(std::pow(f.a, g), g * std::pow(f.a, g - 1.0), f.v); }
  // b^g for a constant base b > 0: d = log(b) b^g dg.
  friend Dual pow(double b, const Dual& g) {
    const double p = std::pow(b, g.a);
    return Scaled(p, std::log(b) * p, g.v);
  }
  friend Dual pow(const Dual& f, const Dual& g) {
    const double p = std::pow(f.a, g.a);
    const double df = g.a * std::pow(f.a, g.a - 1.0);
    const double dg = p * std::log(f.a);
    Dual r(p);
    for (int i = 0; i < N; ++i) r.v[i] = df * f.v[i] + dg * g.v[i];
    return r;
  }
  friend bool isfinite(const Dual& f) {
    if (!std::isfinite(f.a)) return false;
    for (double d : f.v)
      if (!std::isfinite(d)) return false;
    return true;
  }
  friend bool isnan(const Dual& f) {
    if (std::isnan(f.a)) return true;
    for (double d : f.v)
      if (std::isnan(d)) return true;
    return false;
  }
};

}  // namespace galata

namespace Eigen {

template <int N>
struct NumTraits<galata::Dual<N>> : GenericNumTraits<galata::Dual<N>> {
  using Real = galata::Dual<N>;
  using NonInteger = galata::Dual<N>;
  using Nested = galata::Dual<N>;
  using Literal = galata::Dual<N>;
  static Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static Real dummy_precision() { return Real(1e-12); }
  static Real highest() { return Real(std::numeric_limits<double>::max()); }
  static Real lowest() { return Real(-std::numeric_limits<double>::max()); }
  static int digits10() { return NumTraits<double>::digits10(); }
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 1,
    MulCost = 3,
  };
};

template <typename BinaryOp, int N>
struct ScalarBinaryOpTraits<galata::Dual<N>, double, BinaryOp> {
  using ReturnType = galata::Dual<N>;
};
template <typename BinaryOp, int N>
struct ScalarBinaryOpTraits<double, galata::Dual<N>, BinaryOp> {
  using ReturnType = galata::Dual<N>;
};

}  // namespace Eigen

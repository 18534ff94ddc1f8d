#include "galata/robustness/frequency_evaluator.hpp"


#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "checks.hpp"
#include "galata/lapack/lapack.hpp"

namespace galata::robustness {

namespace {

using Complex = std::complex<double>;
// A continuous system whose largest |A_ij| lies outside [1/kScaleAbove, kScaleAbove] is
// evaluated in a scaled frequency (the constructor): 2^60, where A^2 is still far from
// double's range but rounding relative to the scale no longer dominates.
constexpr double kScaleAbove = 1152921504606846976.0;  // 2^60

// The O(n^2) kernel. M = pI - H^T is LOWER Hessenberg; its single superdiagonal is removed
// by column operations between adjacent columns with partial pivoting, M E_0 ... E_{n-2} = L.
// Each finished column of L is used at once for forward substitution (an axpy, so no
// floating-point reduction needs reordering to vectorise), and x = E_0 ... E_{n-2} v at the
// end. Kept in split real/imaginary arrays so that the inner loops vectorise at -O2.

// No pivot swap: the active column stays as L's column; the next column loses l * active.
void EliminateKeep(int len, const double* __restrict next, const double* __restrict ar,
                   const double* __restrict ai, double* __restrict nr, double* __restrict ni,
                   double lr, double li) {
  int i = 0;
  for (; i + 1 < len; i += 2) {
    const double xr0 = ar[i], xi0 = ai[i], xr1 = ar[i + 1], xi1 = ai[i + 1];
    nr[i] = -next[i] - (lr * xr0 - li * xi0);
    nr[i + 1] = -next[i + 1] - (lr * xr1 - li * xi1);
    ni[i] = -(lr * xi0 + li * xr0);
    ni[i + 1] = -(lr * xi1 + li * xr1);
  }
  for (; i < len; ++i) {
    nr[i] = -next[i] - (lr * ar[i] - li * ai[i]);
    ni[i] = -(lr * ai[i] + li * ar[i]);
  }
}

// Swap: the (real) next column becomes L's column; the active column loses l * next.
void EliminateSwap(int len, const double* __restrict next, const double* __restrict ar,
                   const double* __restrict ai, double* __restrict nr, double* __restrict ni,
                   double lr, double li) {
  int i = 0;
  for (; i + 1 < len; i += 2) {
    const double x0 = -next[i], x1 = -next[i + 1];
    nr[i] = ar[i] - lr * x0;
    nr[i + 1] = ar[i + 1] - lr * x1;
    ni[i] = ai[i] - li * x0;
    ni[i + 1] = ai[i + 1] - li * x1;
  }
  for (; i < len; ++i) {
    nr[i] = ar[i] + lr * next[i];
    ni[i] = ai[i] + li * next[i];
  }
}

// r -= x * v for a complex column x.
void AxpyComplex(int len, const double* __restrict xr, const double* __restrict xi, double vr,
                 double vi, double* __restrict rr, double* __restrict ri) {
  int i = 0;
  for (; i + 1 < len; i += 2) {
    rr[i] -= xr[i] * vr - xi[i] * vi;
    rr[i + 1] -= xr[i + 1] * vr - xi[i + 1] * vi;
    ri[i] -= xr[i] * vi + xi[i] * vr;
    ri[i + 1] -= xr[i + 1] * vi + xi[i + 1] * vr;
  }
  for (; i < len; ++i) {
    rr[i] -= xr[i] * vr - xi[i] * vi;
    ri[i] -= xr[i] * vi + xi[i] * vr;
  }
}

// r -= (-next) * v for a real column -next.
void AxpyReal(int len, const double* __restrict next, double vr, double vi, double* __restrict rr,
              double* __restrict ri) {
  int i = 0;
  for (; i + 1 < len; i += 2) {
    rr[i] += next[i] * vr;
    rr[i + 1] += next[i + 1] * vr;
    ri[i] += next[i] * vi;
    ri[i + 1] += next[i + 1] * vi;
  }
  for (; i < len; ++i) {
    rr[i] += next[i] * vr;
    ri[i] += next[i] * vi;
  }
}

// The single right-hand side case fuses the forward substitution with the elimination, so
// that each entry of the active column is read once.
void KeepFused(int len, const double* __restrict next, const double* __restrict ar,
               const double* __restrict ai, double* __restrict nr, double* __restrict ni, double lr,
               double li, double vr, double vi, double* __restrict rr, double* __restrict ri) {
  int i = 0;
  for (; i + 1 < len; i += 2) {
    const double xr0 = ar[i], xi0 = ai[i], xr1 = ar[i + 1], xi1 = ai[i + 1];
    rr[i] -= xr0 * vr - xi0 * vi;
    rr[i + 1] -= xr1 * vr - xi1 * vi;
    ri[i] -= xr0 * vi + xi0 * vr;
    ri[i + 1] -= xr1 * vi + xi1 * vr;
    nr[i] = -next[i] - (lr * xr0 - li * xi0);
    nr[i + 1] = -next[i + 1] - (lr * xr1 - li * xi1);
    ni[i] = -(lr * xi0 + li * xr0);
    ni[i + 1] = -(lr * xi1 + li * xr1);
  }
  for (; i < len; ++i) {
    const double xr = ar[i], xi = ai[i];
    rr[i] -= xr * vr - xi * vi;
    ri[i] -= xr * vi + xi * vr;
    nr[i] = -next[i] - (lr * xr - li * xi);
    ni[i] = -(lr * xi + li * xr);
  }
}

void SwapFused(int len, const double* __restrict next, const double* __restrict ar,
               const double* __restrict ai, double* __restrict nr, double* __restrict ni, double lr,
               double li, double vr, double vi, double* __restrict rr, double* __restrict ri) {
  int i = 0;
  for (; i + 1 < len; i += 2) {
    const double x0 = -next[i], x1 = -next[i + 1];
    rr[i] -= x0 * vr;
    rr[i + 1] -= x1 * vr;
    ri[i] -= x0 * vi;
    ri[i + 1] -= x1 * vi;
    nr[i] = ar[i] - lr * x0;
    nr[i + 1] = ar[i + 1] - lr * x1;
    ni[i] = ai[i] - li * x0;
    ni[i + 1] = ai[i + 1] - li * x1;
  }
  for (; i < len; ++i) {
    const double x = -next[i];
    rr[i] -= x * vr;
    ri[i] -= x * vi;
    nr[i] = ar[i] - lr * x;
    ni[i] = ai[i] - li * x;
  }
}

Complex Divide(double nr, double ni, double dr, double di) {
  // Smith's algorithm: no overflow for large or small denominators.
  if (std::abs(dr) >= std::abs(di)) {
    const double r = di / dr, den = dr + di * r;
    return {(nr + ni * r) / den, (ni - nr * r) / den};
  }
  const double r = dr / di, den = dr * r + di;
  return {(nr * r + ni) / den, (ni * r - nr) / den};
}

}  // namespace

// Solve's right-hand sides and workspace, one per call so that concurrent calls never share
// them, in one allocation (its cost: docs/adr/0006-thread-safety.md). Every entry is written
// before it is read, so a fresh buffer gives the bits a reused one gave. Each array starts at
// an even offset, so that rr and ri, which Eigen reads, keep the 16-byte alignment malloc gave
// the vectors they replace.
struct FrequencyEvaluator::Scratch {
  Scratch(int n, int columns)
      : rhs(Even(static_cast<std::size_t>(n) * static_cast<std::size_t>(columns))),
        column(Even(static_cast<std::size_t>(n))),
        buffer(2 * rhs + 7 * column, 0.0) {}
  Scratch(const Scratch&) = delete;  // the pointers below point into `buffer`
  Scratch& operator=(const Scratch&) = delete;
  static std::size_t Even(std::size_t size) { return size + size % 2; }
  double* At(std::size_t offset) { return buffer.data() + offset; }

  const std::size_t rhs, column;
  std::vector<double> buffer;
  // Z's real and imaginary parts, columns of n (R on entry).
  double* const rr = At(0);
  double* const ri = At(rhs);
  // The two active columns of L (real, imaginary), the multipliers and the pivot swaps.
  double* const active[2][2] = {{At(2 * rhs), At(2 * rhs + column)},
                                {At(2 * rhs + 2 * column), At(2 * rhs + 3 * column)}};
  double* const lr = At(2 * rhs + 4 * column);
  double* const li = At(2 * rhs + 5 * column);
  double* const swapped = At(2 * rhs + 6 * column);  // 1 where the pivot swapped columns
};

FrequencyEvaluator::FrequencyEvaluator(const StateSpace& system, bool balance) {
  detail::ValidateSystem(system, "FrequencyEvaluator");
  sample_time_s_ = system.sample_time_s;
  num_inputs_ = system.num_inputs();
  num_outputs_ = system.num_outputs();
  // The solve carries one right-hand side per output, so a tall system is evaluated through
  // its transpose G^T = B^T (sI - A^T)^-1 C^T + D^T.
  transposed_ = num_outputs_ > num_inputs_;
  Eigen::MatrixXd a = transposed_ ? Eigen::MatrixXd(system.A.transpose()) : system.A;
  Eigen::MatrixXd b = transposed_ ? Eigen::MatrixXd(system.C.transpose()) : system.B;
  Eigen::MatrixXd c = transposed_ ? Eigen::MatrixXd(system.B.transpose()) : system.C;
  d_ = transposed_ ? Eigen::MatrixXd(system.D.transpose()) : system.D;
  const int n = static_cast<int>(a.rows());
  // Discrete time works on the delta form F = A - I (exact for entries of A in [0.5, 2]): the
  // poles near z = 1 and the evaluation near w = 0 keep their digits.
  if (is_discrete()) a -= Eigen::MatrixXd::Identity(n, n);
  if (n > 0 && balance) {
    // Diagonal scaling only (job 'S'): a similarity that is exact in floating point.
    const Eigen::VectorXd scale = lapack::BalanceByScaling(a);
    if (scale.size() != n) throw std::runtime_error("FrequencyEvaluator: DGEBAL failed");
    for (int i = 0; i < n; ++i) {
      b.row(i) /= scale(i);
      c.col(i) *= scale(i);
    }
  }
  if (n > 0 && !is_discrete()) {
    // A continuous system whose A is far from unit scale is evaluated in s / sigma, sigma a
    // power of four: (sI - A)^-1 = ((s/sigma) I - A/sigma)^-1 / sigma, split evenly between B
    // and C. Exact, and it keeps the squared level-set problems (A^2) inside double's range.
    const double largest = a.cwiseAbs().maxCoeff();
    if (largest > kScaleAbove || (largest > 0.0 && largest < 1.0 / kScaleAbove)) {
      const int half = static_cast<int>(std::lround(std::log2(largest) / 2.0));
      frequency_scale_ = std::ldexp(1.0, 2 * half);
      a = a * std::ldexp(1.0, -2 * half);
      b = b * std::ldexp(1.0, -half);
      c = c * std::ldexp(1.0, -half);
    }
  }
  working_ = a;
  if (n > 0) {
    Eigen::HessenbergDecomposition<Eigen::MatrixXd> hess(a);
    h_ = hess.matrixH();
    const Eigen::MatrixXd q = hess.matrixQ();
    b_ = q.transpose() * b;
    c_ = c * q;
  } else {
    h_.resize(0, 0);
    b_ = b;
    c_ = c;
  }
  h_rows_ = h_.transpose();
}

double FrequencyEvaluator::nyquist_rad_s() const {
  return is_discrete() ? std::numbers::pi / sample_time_s_
                       : std::numeric_limits<double>::infinity();
}

std::complex<double> FrequencyEvaluator::PointAt(double frequency_rad_s) const {
  if (!is_discrete()) return {0.0, frequency_rad_s};
  const double theta = frequency_rad_s * sample_time_s_;
  return {std::cos(theta), std::sin(theta)};
}

std::complex<double> FrequencyEvaluator::WorkingPoint(double frequency_rad_s) const {
  if (!is_discrete()) return {0.0, frequency_rad_s / frequency_scale_};
  // z - 1 = (cos theta - 1) + j sin theta, with cos theta - 1 = -2 sin^2(theta / 2).
  const double theta = frequency_rad_s * sample_time_s_;
  const double half = std::sin(0.5 * theta);
  return {-2.0 * half * half, std::sin(theta)};
}

std::complex<double> FrequencyEvaluator::ToWorkingPoint(std::complex<double> point) const {
  return is_discrete() ? point - 1.0 : point / frequency_scale_;
}

bool FrequencyEvaluator::Solve(std::complex<double> point, int columns, Scratch& scratch) const {
  const int n = num_states();
  if (n == 0) return true;
  double* const rr = scratch.rr;
  double* const ri = scratch.ri;
  const auto& active = scratch.active;
  double* const mult_r = scratch.lr;
  double* const mult_i = scratch.li;
  double* const swapped = scratch.swapped;
  const double pr = point.real(), pi = point.imag();
  const double* ht = h_rows_.data();
  int cur = 0;
  {
    double* ar = active[0][0];
    double* ai = active[0][1];
    for (int i = 0; i < n; ++i) {
      ar[i] = -ht[i];
      ai[i] = 0.0;
    }
    ar[0] += pr;
    ai[0] += pi;
  }
  bool singular = false;
  for (int k = 0; k < n - 1; ++k) {
    const double* ar = active[cur][0];
    const double* ai = active[cur][1];
    double* nr = active[1 - cur][0];
    double* ni = active[1 - cur][1];
    const double* next = ht + static_cast<std::ptrdiff_t>(k + 1) * n;  // -(column k+1 of M)
    const double sup = -next[k];
    const double ur = ar[k], ui = ai[k];
    const bool swap = std::abs(sup) > std::abs(ur) + std::abs(ui);
    const int i0 = k + 1, len = n - i0;
    const auto sk = static_cast<std::size_t>(k);
    if (!swap) {
      if (ur == 0.0 && ui == 0.0) singular = true;
      const Complex l = singular ? Complex(0.0, 0.0) : Divide(sup, 0.0, ur, ui);
      mult_r[sk] = l.real();
      mult_i[sk] = l.imag();
      swapped[sk] = 0.0;
      if (columns == 1) {
        const Complex v = Divide(rr[sk], ri[sk], ur, ui);
        rr[sk] = v.real();
        ri[sk] = v.imag();
        KeepFused(len, next + i0, ar + i0, ai + i0, nr + i0, ni + i0, l.real(), l.imag(), v.real(),
                  v.imag(), rr + i0, ri + i0);
      } else {
        for (int j = 0; j < columns; ++j) {
          double* r = rr + static_cast<std::ptrdiff_t>(j) * n;
          double* s = ri + static_cast<std::ptrdiff_t>(j) * n;
          const Complex v = Divide(r[k], s[k], ur, ui);
          r[k] = v.real();
          s[k] = v.imag();
          AxpyComplex(len, ar + i0, ai + i0, v.real(), v.imag(), r + i0, s + i0);
        }
        EliminateKeep(len, next + i0, ar + i0, ai + i0, nr + i0, ni + i0, l.real(), l.imag());
      }
      nr[i0] += pr;
      ni[i0] += pi;
    } else {
      const double lr = ur / sup, li = ui / sup;
      mult_r[sk] = lr;
      mult_i[sk] = li;
      swapped[sk] = 1.0;
      if (columns == 1) {
        const double vr = rr[sk] / sup, vi = ri[sk] / sup;
        rr[sk] = vr;
        ri[sk] = vi;
        SwapFused(len, next + i0, ar + i0, ai + i0, nr + i0, ni + i0, lr, li, vr, vi,
                  rr + i0, ri + i0);
        rr[static_cast<std::size_t>(i0)] -= pr * vr - pi * vi;
        ri[static_cast<std::size_t>(i0)] -= pr * vi + pi * vr;
      } else {
        for (int j = 0; j < columns; ++j) {
          double* r = rr + static_cast<std::ptrdiff_t>(j) * n;
          double* s = ri + static_cast<std::ptrdiff_t>(j) * n;
          const double vr = r[k] / sup, vi = s[k] / sup;
          r[k] = vr;
          s[k] = vi;
          AxpyReal(len, next + i0, vr, vi, r + i0, s + i0);
          // The next column's diagonal entry also carries the point p.
          r[i0] -= pr * vr - pi * vi;
          s[i0] -= pr * vi + pi * vr;
        }
        EliminateSwap(len, next + i0, ar + i0, ai + i0, nr + i0, ni + i0, lr, li);
      }
      nr[i0] -= lr * pr - li * pi;
      ni[i0] -= lr * pi + li * pr;
    }
    cur = 1 - cur;
  }
  const double ur = active[cur][0][static_cast<std::size_t>(n - 1)];
  const double ui = active[cur][1][static_cast<std::size_t>(n - 1)];
  if (ur == 0.0 && ui == 0.0) singular = true;
  if (singular) return false;
  for (int j = 0; j < columns; ++j) {
    double* r = rr + static_cast<std::ptrdiff_t>(j) * n;
    double* s = ri + static_cast<std::ptrdiff_t>(j) * n;
    const Complex v = Divide(r[n - 1], s[n - 1], ur, ui);
    r[n - 1] = v.real();
    s[n - 1] = v.imag();
    // x = E_0 ... E_{n-2} v, applied from the right-most factor.
    for (int k = n - 2; k >= 0; --k) {
      const auto sk = static_cast<std::size_t>(k);
      const double lr = mult_r[sk], li = mult_i[sk];
      r[k] -= lr * r[k + 1] - li * s[k + 1];
      s[k] -= lr * s[k + 1] + li * r[k + 1];
      if (swapped[sk] != 0.0) {
        std::swap(r[k], r[k + 1]);
        std::swap(s[k], s[k + 1]);
      }
    }
  }
  return true;
}

Eigen::MatrixXcd FrequencyEvaluator::EvaluateReduced(std::complex<double> point) const {
  const int n = num_states(), p = static_cast<int>(c_.rows()), m = static_cast<int>(b_.cols());
  Eigen::MatrixXcd g = d_.cast<Complex>();
  if (n == 0) return g;
  Scratch scratch(n, p);
  for (int j = 0; j < p; ++j)
    for (int i = 0; i < n; ++i) scratch.rr[static_cast<std::size_t>(j) * n + i] = c_(j, i);
  if (!Solve(point, p, scratch)) {
    g.setConstant(Complex(std::numeric_limits<double>::infinity(), 0.0));
    return g;
  }
  // G_jk = sum_i z_ij B_ik + D_jk with z_j = (pI - H^T)^-1 c_j^T.
  Eigen::Map<const Eigen::MatrixXd> zr(scratch.rr, n, p), zi(scratch.ri, n, p);
  g.real() += zr.transpose() * b_;
  g.imag() += zi.transpose() * b_;
  (void)m;
  return g;
}

Eigen::MatrixXcd FrequencyEvaluator::EvaluateAt(std::complex<double> point) const {
  Eigen::MatrixXcd g = EvaluateReduced(ToWorkingPoint(point));
  return transposed_ ? Eigen::MatrixXcd(g.transpose()) : g;
}

Eigen::MatrixXcd FrequencyEvaluator::Evaluate(double frequency_rad_s) const {
  Eigen::MatrixXcd g = EvaluateReduced(WorkingPoint(frequency_rad_s));
  return transposed_ ? Eigen::MatrixXcd(g.transpose()) : g;
}

Eigen::MatrixXcd FrequencyEvaluator::ValueAtInfinity() const {
  if (is_discrete()) return Evaluate(nyquist_rad_s());
  Eigen::MatrixXcd g = d_.cast<Complex>();
  return transposed_ ? Eigen::MatrixXcd(g.transpose()) : g;
}

Eigen::MatrixXcd FrequencyEvaluator::Derivative(double frequency_rad_s) const {
  const int n = num_states(), p = static_cast<int>(c_.rows()), m = static_cast<int>(b_.cols());
  Eigen::MatrixXcd dg = Eigen::MatrixXcd::Zero(p, m);
  if (n > 0) {
    const Complex point = WorkingPoint(frequency_rad_s);
    Scratch scratch(n, p);
    for (int j = 0; j < p; ++j)
      for (int i = 0; i < n; ++i) scratch.rr[static_cast<std::size_t>(j) * n + i] = c_(j, i);
    bool ok = Solve(point, p, scratch);
    ok = ok && Solve(point, p, scratch);  // (pI - H^T)^-2 C^T
    if (!ok) {
      dg.setConstant(Complex(std::numeric_limits<double>::infinity(), 0.0));
    } else {
      Eigen::Map<const Eigen::MatrixXd> zr(scratch.rr, n, p), zi(scratch.ri, n, p);
      dg.real() = -(zr.transpose() * b_);
      dg.imag() = -(zi.transpose() * b_);
      // Chain rule: dp/domega = j / sigma (continuous) or j Ts z (discrete, p = z - 1).
      const Complex dp = is_discrete() ? Complex(0.0, sample_time_s_) * PointAt(frequency_rad_s)
                                       : Complex(0.0, 1.0 / frequency_scale_);
      dg *= dp;
    }
  }
  return transposed_ ? Eigen::MatrixXcd(dg.transpose()) : dg;
}

const StabilityCertificate& FrequencyEvaluator::Stability() const {
  StabilityCache& cache = *stability_;
  std::call_once(cache.once, [&] {
    // Certified on the balanced working matrix (A / sigma, or the delta form A - I), then
    // brought back to the s- or z-plane.
    StabilityCertificate s = is_discrete() ? CertifyDiscreteStability(working_)
                                           : CertifyContinuousStability(working_);
    if (!is_discrete()) {
      s.poles *= frequency_scale_;
      s.error_bounds *= frequency_scale_;
      s.decisive_distance *= frequency_scale_;
      s.decisive_bound *= frequency_scale_;
      s.spectral_abscissa *= frequency_scale_;
    }
    cache.value = std::move(s);
  });
  return *cache.value;
}

const Eigen::VectorXcd& FrequencyEvaluator::Poles() const { return Stability().poles; }

bool FrequencyEvaluator::NearPole(double frequency_rad_s) const {
  const StabilityCertificate& s = Stability();
  if (!s.ok) return false;
  const Complex p = WorkingPoint(frequency_rad_s);
  const double eps = std::numeric_limits<double>::epsilon();
  for (Eigen::Index i = 0; i < s.working_eigenvalues.size(); ++i) {
    const Complex mu = s.working_eigenvalues(i);
    const double bound = s.error_bounds(i) / (is_discrete() ? 1.0 : frequency_scale_);
    if (std::abs(p - mu) <= std::max(bound, 4.0 * eps * std::max(std::abs(mu), std::abs(p))))
      return true;
  }
  return false;
}

}  // namespace galata::robustness

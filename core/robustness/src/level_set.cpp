#include "galata/robustness/level_set.hpp"
#include "galata/core/format.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "galata/lapack/lapack.hpp"

namespace galata::robustness {

namespace {

using Complex = std::complex<double>;
constexpr double kEps = std::numeric_limits<double>::epsilon();
// A double root splits into a complex pair about sqrt(eps) apart: accept pairs that close.
constexpr double kNearReal = 1e-6;
// Below this feedthrough of the Cayley transform the n x n matrix would carry 1/df: use the
// (n + 1) pencil instead, which keeps every entry bounded.
constexpr double kDirectFeedthrough = 0.05;
// The Hamiltonian matrix replaces the pencil when sigma_max(D / gamma)^2 is at most this.
constexpr double kMatrixRouteFeedthrough = 0.5;

double MatrixScale(const Eigen::MatrixXd& m) {
  return m.size() == 0 ? 0.0 : m.cwiseAbs().colwise().sum().maxCoeff();
}

// Real roots in mu = w^2 (an exact real root of a real problem stays real under rounding).
void AcceptSquared(Complex mu, double tau, std::vector<double>& w) {
  if (!std::isfinite(mu.real()) || !std::isfinite(mu.imag())) return;
  if (std::abs(mu.imag()) > kNearReal * std::abs(mu) + tau) return;
  if (mu.real() < -tau) return;
  // A root pushed just below zero by rounding keeps its magnitude as a starting point: Newton
  // could not leave w = 0, where |G| is stationary.
  w.push_back(std::sqrt(std::abs(mu.real())));
}

// Real roots eta = 1 - cos(w Ts) = 2 sin^2(w Ts / 2) in [0, 2]: the delta form keeps the
// roots near w = 0 to full relative accuracy, where cos(w Ts) would lose them against 1.
void AcceptDelta(Complex eta, double tau, double ts, std::vector<double>& w) {
  if (!std::isfinite(eta.real()) || !std::isfinite(eta.imag())) return;
  if (std::abs(eta.imag()) > kNearReal * std::abs(eta) + tau) return;
  if (eta.real() < -tau || eta.real() > 2.0 + tau + kNearReal) return;
  // Pushed just outside [0, 2] by rounding: keep the magnitude as a starting point.
  const double e = std::min(std::abs(eta.real()), 2.0);
  w.push_back(2.0 * std::asin(std::sqrt(0.5 * e)) / ts);
}

void AcceptImaginaryAxis(Complex s, double tau, std::vector<double>& w) {
  if (!std::isfinite(s.real()) || !std::isfinite(s.imag())) return;
  if (std::abs(s.real()) > kNearReal * std::abs(s) + tau) return;
  w.push_back(std::abs(s.imag()));
}

void AcceptUnitCircle(Complex z, double ts, std::vector<double>& w) {
  if (!std::isfinite(z.real()) || !std::isfinite(z.imag())) return;
  if (std::abs(std::abs(z) - 1.0) > kNearReal) return;
  w.push_back(std::abs(std::arg(z)) / ts);
}

// The working state matrix as the pencils need it: A / sigma (continuous) or A = F + I
// (discrete; the delta form is undone here, where the symplectic pencil needs A itself).
Eigen::MatrixXd StateMatrix(const FrequencyEvaluator& g) {
  const Eigen::MatrixXd& h = g.hessenberg();
  if (!g.is_discrete()) return h;
  return h + Eigen::MatrixXd::Identity(h.rows(), h.cols());
}

struct Roots {
  bool ok = true;
  std::string method;
  int size = 0;
  std::vector<double> w;
};

// Finite generalised eigenvalues of (m, n), handed to `accept`.
template <typename Accept>
bool ForEachPencilRoot(const Eigen::MatrixXd& m, const Eigen::MatrixXd& n, Accept accept) {
  const lapack::PencilSpectrum e = lapack::PencilEigenvalues(m, n);
  if (!e.ok) return false;
  const double scale = std::max({MatrixScale(m), MatrixScale(n), 1.0});
  for (Eigen::Index i = 0; i < e.alpha.size(); ++i) {
    const double beta = e.beta(i);
    // An infinite eigenvalue has beta = 0 in exact arithmetic; rounding leaves beta tiny.
    if (beta == 0.0 || std::abs(e.alpha(i)) > 1e12 * scale * std::abs(beta)) continue;
    accept(e.alpha(i) / beta, scale);
  }
  return true;
}

// K = sign * G / gamma (so that d_K >= 0) closed over unity feedback: the pieces of the
// Cayley transform F = (1 - K)/(1 + K) = 2 (1 + K)^-1 - 1.
struct Cayley {
  Eigen::MatrixXd as;      // A - b_K c / (1 + d_K), the state matrix of F
  Eigen::VectorXd bh;      // b_K / (1 + d_K)
  Eigen::RowVectorXd ch0;  // 2 c / (1 + d_K): F = df - ch0 (sI - As)^-1 bh
  double df = 0.0;         // (1 - d_K)/(1 + d_K), the feedthrough of F
};

Cayley MakeCayley(const FrequencyEvaluator& g, double gamma) {
  const Eigen::MatrixXd& h = g.hessenberg();
  const double d = g.feedthrough()(0, 0);
  const double sign = d >= 0.0 ? 1.0 : -1.0;
  const Eigen::VectorXd bk = g.input_matrix().col(0) * (sign / gamma);
  const Eigen::RowVectorXd c = g.output_matrix().row(0);
  const double dk = std::abs(d) / gamma;
  Cayley out;
  out.as = h - bk * c / (1.0 + dk);
  out.bh = bk / (1.0 + dk);
  out.ch0 = 2.0 * c / (1.0 + dk);
  out.df = (1.0 - dk) / (1.0 + dk);
  return out;
}

// Re F(jw) = df + ch0 As (w^2 I + As^2)^-1 bh: roots in mu = w^2.
Roots SquaredLevelContinuous(const FrequencyEvaluator& g, double gamma) {
  const Cayley cy = MakeCayley(g, gamma);
  const int n = g.num_states();
  const Eigen::MatrixXd m0 = -(cy.as * cy.as);
  const Eigen::RowVectorXd chat = cy.ch0 * cy.as;
  Roots r;
  if (std::abs(cy.df) >= kDirectFeedthrough) {
    const Eigen::MatrixXd m = m0 - cy.bh * chat / cy.df;
    const lapack::Spectrum e = lapack::GeneralEigenvalues(m);
    r.method = "cayley_squared_eig";
    r.size = n;
    r.ok = e.ok;
    const double tau = 100.0 * n * kEps * MatrixScale(m);
    for (Eigen::Index i = 0; i < e.values.size(); ++i) AcceptSquared(e.values(i), tau, r.w);
    return r;
  }
  Eigen::MatrixXd m(n + 1, n + 1), nn = Eigen::MatrixXd::Zero(n + 1, n + 1);
  m << m0, cy.bh, chat, cy.df;
  nn.topLeftCorner(n, n).setIdentity();
  r.method = "cayley_squared_qz";
  r.size = n + 1;
  r.ok = ForEachPencilRoot(m, nn, [&](Complex mu, double scale) {
    AcceptSquared(mu, 100.0 * (n + 1) * kEps * scale, r.w);
  });
  return r;
}

// Discrete, in the delta form G = As - I (the hessenberg() of a discrete evaluator is A - I):
// Re F(e^{jwTs}) = df + ch0 (eta I + G)(G^2 + 2 eta (G + I))^-1 bh with eta = 1 - cos(w Ts),
// a pencil of size n + 1 in eta.
Roots SquaredLevelDiscrete(const FrequencyEvaluator& g, double gamma) {
  const Cayley cy = MakeCayley(g, gamma);
  const int n = g.num_states();
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd m(n + 1, n + 1), nn = Eigen::MatrixXd::Zero(n + 1, n + 1);
  m.topLeftCorner(n, n) = cy.as * cy.as;
  m.topRightCorner(n, 1) = -cy.bh;
  m.bottomLeftCorner(1, n) = cy.ch0 * cy.as;
  m(n, n) = cy.df;
  nn.topLeftCorner(n, n) = -2.0 * (cy.as + id);
  nn.bottomLeftCorner(1, n) = -cy.ch0;
  Roots r;
  r.method = "cayley_delta_qz";
  r.size = n + 1;
  const double ts = g.sample_time_s();
  r.ok = ForEachPencilRoot(m, nn, [&](Complex eta, double scale) {
    AcceptDelta(eta, 100.0 * (n + 1) * kEps * scale, ts, r.w);
  });
  return r;
}

// Im G(jw) = -w c (w^2 I + H^2)^-1 b: zeros of an n-state system in mu = w^2.
Roots SquaredPhaseContinuous(const FrequencyEvaluator& g) {
  const int n = g.num_states();
  const Eigen::MatrixXd& h = g.hessenberg();
  Eigen::MatrixXd m(n + 1, n + 1), nn = Eigen::MatrixXd::Zero(n + 1, n + 1);
  m << -(h * h), g.input_matrix().col(0), g.output_matrix().row(0), 0.0;
  nn.topLeftCorner(n, n).setIdentity();
  Roots r;
  r.method = "squared_zeros_qz";
  r.size = n + 1;
  r.ok = ForEachPencilRoot(m, nn, [&](Complex mu, double scale) {
    AcceptSquared(mu, 100.0 * (n + 1) * kEps * scale, r.w);
  });
  return r;
}

// Im G(e^{jwTs}) = -sin(wTs) c (F^2 + 2 eta (F + I))^-1 b with F = A - I: zeros in
// eta = 1 - cos(wTs).
Roots SquaredPhaseDiscrete(const FrequencyEvaluator& g) {
  const int n = g.num_states();
  const Eigen::MatrixXd& f = g.hessenberg();
  Eigen::MatrixXd m(n + 1, n + 1), nn = Eigen::MatrixXd::Zero(n + 1, n + 1);
  m << f * f, -g.input_matrix().col(0), g.output_matrix().row(0), 0.0;
  nn.topLeftCorner(n, n) = -2.0 * (f + Eigen::MatrixXd::Identity(n, n));
  Roots r;
  r.method = "delta_zeros_qz";
  r.size = n + 1;
  const double ts = g.sample_time_s();
  r.ok = ForEachPencilRoot(m, nn, [&](Complex eta, double scale) {
    AcceptDelta(eta, 100.0 * (n + 1) * kEps * scale, ts, r.w);
  });
  return r;
}

// sigma(G) = gamma, continuous, with R = I - Dk' Dk well conditioned (Dk = D / gamma): the
// input u = R^-1 (Dk' C x + Bk' p) eliminated from the extended pencil leaves the 2n x 2n
// Hamiltonian matrix
//   [ A + Bk R^-1 Dk' C           Bk R^-1 Bk'          ]
//   [ -C' (I + Dk R^-1 Dk') C     -(A + Bk R^-1 Dk' C)' ],
// whose eigenvalues (QR, DGEEV) cost about 0.4 of the pencil's QZ on this machine (ADR 0014).
bool HamiltonianMatrixLevel(const FrequencyEvaluator& g, double gamma, Roots& r) {
  const int n = g.num_states();
  const Eigen::MatrixXd bk = g.input_matrix() / gamma;
  const Eigen::MatrixXd& c = g.output_matrix();
  const Eigen::MatrixXd dk = g.feedthrough() / gamma;
  Eigen::MatrixXd f = g.hessenberg();  // A + Bk R^-1 Dk' C
  Eigen::MatrixXd top_right, bottom_left;
  if (dk.cwiseAbs().maxCoeff() == 0.0) {
    top_right = bk * bk.transpose();
    bottom_left = -(c.transpose() * c);
  } else {
    bool ok = false;
    const Eigen::VectorXd sd = lapack::SingularValues(dk, ok);
    // R's smallest eigenvalue is 1 - sigma_max(Dk)^2: keep R^-1 within a factor 2 of I.
    if (!ok || !(sd(0) * sd(0) <= kMatrixRouteFeedthrough)) return false;
    const Eigen::MatrixXd rm =
        Eigen::MatrixXd::Identity(dk.cols(), dk.cols()) - dk.transpose() * dk;
    const Eigen::LLT<Eigen::MatrixXd> llt(rm);
    if (llt.info() != Eigen::Success) return false;
    const Eigen::MatrixXd rinv_bt = llt.solve(bk.transpose());         // R^-1 Bk'
    const Eigen::MatrixXd rinv_dc = llt.solve(dk.transpose() * c);     // R^-1 Dk' C
    f += bk * rinv_dc;
    top_right = bk * rinv_bt;
    bottom_left = -(c.transpose() * c + (dk.transpose() * c).transpose() * rinv_dc);
  }
  Eigen::MatrixXd hm(2 * n, 2 * n);
  hm.topLeftCorner(n, n) = f;
  hm.topRightCorner(n, n) = 0.5 * (top_right + top_right.transpose());
  hm.bottomLeftCorner(n, n) = 0.5 * (bottom_left + bottom_left.transpose());
  hm.bottomRightCorner(n, n) = -f.transpose();
  const lapack::Spectrum e = lapack::GeneralEigenvalues(hm);
  r.method = "hamiltonian_matrix_eig";
  r.size = 2 * n;
  r.ok = e.ok;
  if (!e.ok) return true;
  const double tau = 100.0 * 2 * n * kEps * std::max(MatrixScale(hm), 1.0);
  for (Eigen::Index i = 0; i < e.values.size(); ++i) AcceptImaginaryAxis(e.values(i), tau, r.w);
  return true;
}

// sigma(G) = gamma: the extended Hamiltonian pencil (continuous) or the symplectic pencil
// (discrete) of K = G / gamma at level 1, unknowns (x, costate, u); with `allow_matrix`, the
// Hamiltonian matrix instead where it applies.
Roots PencilLevel(const FrequencyEvaluator& g, double gamma, bool allow_matrix) {
  Roots r;
  if (allow_matrix && !g.is_discrete() && HamiltonianMatrixLevel(g, gamma, r)) return r;
  const int n = g.num_states();
  const Eigen::MatrixXd h = StateMatrix(g);
  const Eigen::MatrixXd bk = g.input_matrix() / gamma;
  const Eigen::MatrixXd& c = g.output_matrix();
  const Eigen::MatrixXd dk = g.feedthrough() / gamma;
  const int m = static_cast<int>(bk.cols());
  const int size = 2 * n + m;
  Eigen::MatrixXd pm = Eigen::MatrixXd::Zero(size, size), pn = Eigen::MatrixXd::Zero(size, size);
  const Eigen::MatrixXd ctc = c.transpose() * c;
  const Eigen::MatrixXd ctd = c.transpose() * dk;
  pm.block(0, 0, n, n) = h;
  pm.block(0, 2 * n, n, m) = bk;
  pm.block(2 * n, 0, m, n) = ctd.transpose();
  pm.block(2 * n, n, m, n) = bk.transpose();
  pm.block(2 * n, 2 * n, m, m) = dk.transpose() * dk - Eigen::MatrixXd::Identity(m, m);
  pn.block(0, 0, n, n).setIdentity();
  r.size = size;
  if (!g.is_discrete()) {
    // s x = A x + B u;  s p = -C^T C x - A^T p - C^T D u;  0 = D^T C x + B^T p + (D^T D - 1) u
    pm.block(n, 0, n, n) = -ctc;
    pm.block(n, n, n, n) = -h.transpose();
    pm.block(n, 2 * n, n, m) = -ctd;
    pn.block(n, n, n, n).setIdentity();
    r.method = "hamiltonian_pencil_qz";
    r.ok = ForEachPencilRoot(pm, pn, [&](Complex s, double scale) {
      AcceptImaginaryAxis(s, 100.0 * size * kEps * scale, r.w);
    });
  } else {
    // z x = A x + B u;  q = z (C^T C x + A^T q + C^T D u);  0 = D^T C x + B^T q + (D^T D - 1) u
    pm.block(n, n, n, n).setIdentity();
    pn.block(n, 0, n, n) = ctc;
    pn.block(n, n, n, n) = h.transpose();
    pn.block(n, 2 * n, n, m) = ctd;
    r.method = "symplectic_pencil_qz";
    const double ts = g.sample_time_s();
    r.ok = ForEachPencilRoot(pm, pn, [&](Complex z, double) { AcceptUnitCircle(z, ts, r.w); });
  }
  return r;
}

// Im G = 0 as the zeros of G(s) - G(-s) (continuous) or G(z) - G(1/z) (discrete), size 2n+1.
Roots PencilPhase(const FrequencyEvaluator& g) {
  const int n = g.num_states();
  const Eigen::MatrixXd h = StateMatrix(g);
  const Eigen::VectorXd b = g.input_matrix().col(0);
  const Eigen::RowVectorXd c = g.output_matrix().row(0);
  const int size = 2 * n + 1;
  Eigen::MatrixXd pm = Eigen::MatrixXd::Zero(size, size), pn = Eigen::MatrixXd::Zero(size, size);
  pm.block(0, 0, n, n) = h;
  pm.block(0, 2 * n, n, 1) = b;
  pm.block(2 * n, 0, 1, n) = c;
  pm.block(2 * n, n, 1, n) = -c;
  pn.block(0, 0, n, n).setIdentity();
  Roots r;
  r.size = size;
  if (!g.is_discrete()) {
    pm.block(n, n, n, n) = -h;
    pm.block(n, 2 * n, n, 1) = -b;
    pn.block(n, n, n, n).setIdentity();
    r.method = "odd_part_pencil_qz";
    r.ok = ForEachPencilRoot(pm, pn, [&](Complex s, double scale) {
      AcceptImaginaryAxis(s, 100.0 * size * kEps * scale, r.w);
    });
  } else {
    pm.block(n, n, n, n).setIdentity();
    pn.block(n, n, n, n) = h;
    pn.block(n, 2 * n, n, 1) = b;
    r.method = "reciprocal_pencil_qz";
    const double ts = g.sample_time_s();
    r.ok = ForEachPencilRoot(pm, pn, [&](Complex z, double) { AcceptUnitCircle(z, ts, r.w); });
  }
  return r;
}

// Newton steps on a scalar condition f(w) = 0, keeping the best point seen.
template <typename Condition>
double Refine(double w, double w_max, Condition condition, double* residual) {
  double best_w = w, best_f = std::numeric_limits<double>::infinity();
  for (int it = 0; it < 40; ++it) {
    double f = 0.0, df = 0.0;
    if (!condition(w, &f, &df) || !std::isfinite(f)) break;
    if (std::abs(f) < best_f) {
      best_f = std::abs(f);
      best_w = w;
    }
    if (best_f <= 4.0 * kEps || !(df != 0.0) || !std::isfinite(df)) break;
    double step = -f / df;
    const double limit = 0.25 * std::max(w, 1e-12);
    step = std::clamp(step, -limit, limit);
    const double next = std::clamp(w + step, 0.0, w_max);
    if (std::abs(next - w) <= 2.0 * kEps * std::max(w, 1e-300)) break;
    w = next;
  }
  *residual = best_f;
  return best_w;
}

Crossings Finish(const FrequencyEvaluator& g, Roots roots, bool siso, bool level, double gamma,
                 const CrossingOptions& options) {
  Crossings out;
  out.method = roots.method;
  out.eigenproblem_size = roots.size;
  out.candidates = static_cast<int>(roots.w.size());
  if (!roots.ok) {
    out.status = AnalysisStatus::kNumericalFailure;
    return out;
  }
  const double w_max = g.nyquist_rad_s();
  // The continuous routes find roots in the working frequency w / sigma.
  for (double& w : roots.w) w *= g.frequency_scale();
  // Relative residual: log |G|/gamma for a level, sin(arg G) for the real axis.
  auto condition = [&](double w, double* f, double* df) {
    const Complex v = g.Evaluate(w)(0, 0);
    const Complex dv = g.Derivative(w)(0, 0);
    if (!std::isfinite(std::abs(v)) || std::abs(v) == 0.0) return false;
    const Complex ratio = dv / v;
    if (level) {
      *f = std::log(std::abs(v) / gamma);
      *df = ratio.real();
    } else {
      *f = v.imag() / std::abs(v);
      *df = (v.real() / std::abs(v)) * ratio.imag();
    }
    return true;
  };
  std::vector<std::pair<double, double>> found;
  for (double w : roots.w) {
    w = std::min(w, w_max);
    double residual = std::numeric_limits<double>::quiet_NaN();
    if (siso && options.refine) {
      w = Refine(w, w_max, condition, &residual);
      if (!(residual <= options.verify_tolerance)) continue;
    }
    found.emplace_back(w, residual);
  }
  std::sort(found.begin(), found.end());
  for (const auto& [w, residual] : found) {
    if (!out.frequency_rad_s.empty() &&
        std::abs(w - out.frequency_rad_s.back()) <= 1e-9 * std::max(w, 1e-300)) {
      if (residual < out.residual.back()) {
        out.frequency_rad_s.back() = w;
        out.residual.back() = residual;
      }
      continue;
    }
    out.frequency_rad_s.push_back(w);
    out.residual.push_back(residual);
  }
  out.status = AnalysisStatus::kConverged;
  return out;
}

bool IsSiso(const FrequencyEvaluator& g) { return g.num_inputs() == 1 && g.num_outputs() == 1; }

LevelSetMethod Resolve(const FrequencyEvaluator& g, LevelSetMethod method, const char* caller) {
  const bool siso = IsSiso(g);
  if (method == LevelSetMethod::kAuto)
    return siso ? LevelSetMethod::kSquaredSiso : LevelSetMethod::kPencil;
  if (method == LevelSetMethod::kSquaredSiso && !siso)
    throw std::invalid_argument(std::string(caller) + ": the squared SISO method needs a 1x1 " +
                                "system, got " + std::to_string(g.num_outputs()) + "x" +
                                std::to_string(g.num_inputs()));
  return method;
}

}  // namespace

const char* ToString(LevelSetMethod method) {
  switch (method) {
    case LevelSetMethod::kAuto:
      return "auto";
    case LevelSetMethod::kSquaredSiso:
      return "squared_siso";
    case LevelSetMethod::kPencil:
      return "pencil";
  }
  return "unknown";
}

void CrossingOptions::Validate() const {
  if (!(verify_tolerance > 0.0) || !std::isfinite(verify_tolerance))
    throw std::invalid_argument("CrossingOptions: verify_tolerance must be positive and finite");
}

Crossings SingularValueCrossings(const FrequencyEvaluator& g, double gamma,
                                 const CrossingOptions& options) {
  options.Validate();
  if (!(gamma > 0.0) || !std::isfinite(gamma))
    throw std::invalid_argument("SingularValueCrossings: gamma = " + FormatNumber(gamma, 17) +
                                " must be positive and finite");
  const LevelSetMethod method = Resolve(g, options.method, "SingularValueCrossings");
  if (g.num_states() == 0) {
    Crossings none;
    none.status = AnalysisStatus::kConverged;
    none.method = "static_gain";
    return none;
  }
  Roots roots;
  if (method == LevelSetMethod::kSquaredSiso)
    roots = g.is_discrete() ? SquaredLevelDiscrete(g, gamma) : SquaredLevelContinuous(g, gamma);
  else
    roots = PencilLevel(g, gamma, options.method == LevelSetMethod::kAuto);
  return Finish(g, std::move(roots), IsSiso(g), true, gamma, options);
}

Crossings RealAxisCrossings(const FrequencyEvaluator& g, const CrossingOptions& options) {
  options.Validate();
  if (!IsSiso(g))
    throw std::invalid_argument("RealAxisCrossings: needs a SISO system, got " +
                                std::to_string(g.num_outputs()) + "x" +
                                std::to_string(g.num_inputs()));
  const LevelSetMethod method = Resolve(g, options.method, "RealAxisCrossings");
  Roots roots;
  if (g.num_states() == 0) {
    roots.method = "static_gain";
  } else if (method == LevelSetMethod::kSquaredSiso) {
    roots = g.is_discrete() ? SquaredPhaseDiscrete(g) : SquaredPhaseContinuous(g);
  } else {
    roots = PencilPhase(g);
  }
  // A real system is real at w = 0 and at the Nyquist frequency whenever it is finite there.
  roots.w.push_back(0.0);
  if (g.is_discrete()) roots.w.push_back(g.nyquist_rad_s());
  Crossings out = Finish(g, roots, true, false, 1.0, options);
  // Drop points where G is not finite or that sit on a pole: no crossing is defined there.
  Crossings kept = out;
  kept.frequency_rad_s.clear();
  kept.residual.clear();
  for (std::size_t i = 0; i < out.frequency_rad_s.size(); ++i) {
    const Complex v = g.Evaluate(out.frequency_rad_s[i])(0, 0);
    if (!std::isfinite(v.real()) || !std::isfinite(v.imag()) || std::abs(v) > 1e300) continue;
    // Within a pole's error bound of a pole on the axis (a sampled integrator's z = 1): the
    // pole itself, not a crossing.
    if (g.NearPole(out.frequency_rad_s[i])) continue;
    kept.frequency_rad_s.push_back(out.frequency_rad_s[i]);
    kept.residual.push_back(out.residual[i]);
  }
  return kept;
}

}  // namespace galata::robustness

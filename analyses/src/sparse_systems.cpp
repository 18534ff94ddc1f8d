#include "galata/analyses/sparse_systems.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <thread>
#include <tuple>

#include <Eigen/SparseCholesky>

#include "galata/lapack/lapack.hpp"

namespace galata {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = std::numeric_limits<double>::epsilon();

using ComplexSparse = Eigen::SparseMatrix<std::complex<double>, Eigen::ColMajor, int>;

// The position of (row, col) in a compressed column-major pattern (it must be there).
int PositionOf(const SparseMatrixd& pattern, int row, int col) {
  const int* begin = pattern.innerIndexPtr() + pattern.outerIndexPtr()[col];
  const int* end = pattern.innerIndexPtr() + pattern.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(begin, end, row);
  return static_cast<int>(it - pattern.innerIndexPtr());
}

bool IsSymmetric(const SparseMatrixd& m) {
  const SparseMatrixd t = m.transpose();
  if (t.nonZeros() != m.nonZeros()) return false;
  return (SparseMatrixd(m - t)).norm() == 0.0;
}

bool PositiveDefinite(const SparseMatrixd& m) {
  Eigen::SimplicialLDLT<SparseMatrixd> ldlt(m);
  if (ldlt.info() != Eigen::Success) return false;
  const Eigen::VectorXd d = ldlt.vectorD();
  // A pivot at rounding level of the largest is not evidence of definiteness.
  return d.minCoeff() > 0.0 && d.minCoeff() > static_cast<double>(m.rows()) * kEps * d.maxCoeff();
}

double SigmaMaxOf(const Eigen::MatrixXcd& g) {
  if (!g.allFinite()) return kInf;
  if (g.size() == 1) return std::abs(g(0, 0));
  const lapack::Svd s = lapack::SingularValueDecomposition(g, false);
  return s.ok ? s.values(0) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

const char* ToString(SystemRoute route) {
  switch (route) {
    case SystemRoute::kAuto: return "auto";
    case SystemRoute::kDense: return "dense";
    case SystemRoute::kSparse: return "sparse";
  }
  return "?";
}

const char* ToString(SparseStability s) {
  return s == SparseStability::kStableSymmetric ? "stable_symmetric_negative_definite" : "not_checked";
}

RouteChoice ChooseRoute(const SparseStateSpace& system, SystemRoute requested) {
  system.Validate();
  RouteChoice c;
  c.states = system.num_states();
  c.nonzeros = system.nonzeros();
  const double n = static_cast<double>(c.states);
  c.density = static_cast<double>(c.nonzeros) / (n * n);
  if (requested != SystemRoute::kAuto) {
    c.route = requested;
    c.automatic = false;
    c.reason = std::string("asked for the ") + ToString(requested) + " route";
    return c;
  }
  const bool sparse = c.states >= kSparseRouteMinStates && c.density <= kSparseRouteMaxDensity;
  c.route = sparse ? SystemRoute::kSparse : SystemRoute::kDense;
  c.reason = sparse ? "at least " + std::to_string(kSparseRouteMinStates) + " states and at most " +
                          std::to_string(static_cast<int>(100 * kSparseRouteMaxDensity)) + "% of n^2 entries"
                    : (c.states < kSparseRouteMinStates ? "fewer than " + std::to_string(kSparseRouteMinStates) + " states"
                                                        : "more than " + std::to_string(static_cast<int>(100 * kSparseRouteMaxDensity)) +
                                                              "% of n^2 entries");
  return c;
}

SparseStability CheckSparseStability(const SparseStateSpace& s) {
  s.Validate();
  if (s.is_discrete() || !IsSymmetric(s.A)) return SparseStability::kNotChecked;
  if (s.has_descriptor() && (!IsSymmetric(s.E) || !PositiveDefinite(s.E))) return SparseStability::kNotChecked;
  const SparseMatrixd minus_a = -s.A;
  return PositiveDefinite(minus_a) ? SparseStability::kStableSymmetric : SparseStability::kNotChecked;
}

SparseFrequencyEvaluator::SparseFrequencyEvaluator(const SparseStateSpace& system)
    : n_(system.num_states()), sample_time_s_(system.sample_time_s), system_(system) {
  system.Validate();
  system_.A.makeCompressed();
  system_.E.makeCompressed();
  // The union of the patterns of A and E (the identity without E), every stored entry kept.
  std::vector<Eigen::Triplet<double, int>> t;
  t.reserve(static_cast<std::size_t>(system.A.nonZeros() + (system.has_descriptor() ? system.E.nonZeros() : n_)));
  for (int k = 0; k < system.A.outerSize(); ++k)
    for (SparseMatrixd::InnerIterator it(system.A, k); it; ++it) t.emplace_back(it.row(), it.col(), 1.0);
  if (system.has_descriptor()) {
    for (int k = 0; k < system.E.outerSize(); ++k)
      for (SparseMatrixd::InnerIterator it(system.E, k); it; ++it) t.emplace_back(it.row(), it.col(), 1.0);
  } else {
    for (int i = 0; i < n_; ++i) t.emplace_back(i, i, 1.0);
  }
  SparseMatrixd pattern(n_, n_);
  pattern.setFromTriplets(t.begin(), t.end());
  pattern.makeCompressed();
  for (int k = 0; k < system_.A.outerSize(); ++k)
    for (SparseMatrixd::InnerIterator it(system_.A, k); it; ++it) a_position_.push_back(PositionOf(pattern, it.row(), it.col()));
  if (system.has_descriptor()) {
    for (int k = 0; k < system.E.outerSize(); ++k)
      for (SparseMatrixd::InnerIterator it(system.E, k); it; ++it) e_position_.push_back(PositionOf(pattern, it.row(), it.col()));
  } else {
    for (int i = 0; i < n_; ++i) e_position_.push_back(PositionOf(pattern, i, i));
  }
  pattern_ = std::make_shared<const sparse_lu::Pattern>(
      n_, std::vector<int>(pattern.outerIndexPtr(), pattern.outerIndexPtr() + n_ + 1),
      std::vector<int>(pattern.innerIndexPtr(), pattern.innerIndexPtr() + pattern.nonZeros()));
  b_ = system.B.cast<std::complex<double>>();
  c_ = system.C.cast<std::complex<double>>();
  d_ = system.D.cast<std::complex<double>>();
  minus_a_.assign(static_cast<std::size_t>(pattern_->nonzeros()), 0.0);
  std::size_t k = 0;
  for (int j = 0; j < system_.A.outerSize(); ++j)
    for (SparseMatrixd::InnerIterator it(system_.A, j); it; ++it) minus_a_[static_cast<std::size_t>(a_position_[k++])] -= it.value();
  // The pivot order of one factorisation, at a point unlikely to be a pole (j 0.618 rad/s, or
  // z = exp(j 0.618 pi) in discrete time), serves every frequency whose pivot growth allows it.
  reference_ = pattern_->MakeReference(Values(is_discrete() ? std::polar(1.0, 0.6180339887 * std::numbers::pi)
                                                            : std::complex<double>(0.0, 0.6180339887)));
}

std::vector<std::complex<double>> SparseFrequencyEvaluator::Values(std::complex<double> point) const {
  std::vector<std::complex<double>> values = minus_a_;
  if (system_.has_descriptor()) {
    std::size_t k = 0;
    for (int j = 0; j < system_.E.outerSize(); ++j)
      for (SparseMatrixd::InnerIterator it(system_.E, j); it; ++it) values[static_cast<std::size_t>(e_position_[k++])] += point * it.value();
  } else {
    for (int p : e_position_) values[static_cast<std::size_t>(p)] += point;
  }
  return values;
}

namespace {

// A refactorisation whose pivot growth exceeds this (KLU's reciprocal pivot growth below its
// inverse) is redone with fresh partial pivoting. A residual check of the solution instead cost
// more than the refactorisation saved (ADR 0013).
constexpr double kMaxRefactorPivotGrowth = 100.0;

}  // namespace

bool SparseFrequencyEvaluator::SolveAt(std::complex<double> point, Eigen::MatrixXcd& x, bool transpose,
                                       double* pivot_ratio) const {
  const sparse_lu::Factorization f = pattern_->Refactor(reference_, Values(point), 1.0 / kMaxRefactorPivotGrowth);
  *pivot_ratio = f.reciprocal_pivot_growth();
  if (!f.ok() || !(*pivot_ratio > kEps)) return false;
  f.Solve(x, transpose);
  return true;
}

double SparseFrequencyEvaluator::nyquist_rad_s() const {
  return sample_time_s_ > 0.0 ? std::numbers::pi / sample_time_s_ : kInf;
}

std::complex<double> SparseFrequencyEvaluator::PointAt(double w) const {
  if (!(w >= 0.0) || !std::isfinite(w))
    throw std::invalid_argument("SparseFrequencyEvaluator: a frequency must be finite and non-negative, got " + std::to_string(w));
  return sample_time_s_ > 0.0 ? std::polar(1.0, w * sample_time_s_) : std::complex<double>(0.0, w);
}

SparseFrequencyEvaluator::Value SparseFrequencyEvaluator::EvaluateAt(std::complex<double> point) const {
  Value out;
  const bool transpose = num_outputs() < num_inputs();
  Eigen::MatrixXcd x = transpose ? Eigen::MatrixXcd(c_.transpose()) : Eigen::MatrixXcd(b_);
  if (!SolveAt(point, x, transpose, &out.pivot_ratio)) {
    out.pole = true;
    out.g = Eigen::MatrixXcd::Constant(num_outputs(), num_inputs(), std::complex<double>(kInf, 0.0));
    return out;
  }
  out.g = transpose ? Eigen::MatrixXcd(Eigen::MatrixXcd(b_.transpose() * x).transpose()) + d_ : Eigen::MatrixXcd(c_ * x) + d_;
  if (!out.g.allFinite()) {
    out.pole = true;
    out.g = Eigen::MatrixXcd::Constant(num_outputs(), num_inputs(), std::complex<double>(kInf, 0.0));
  }
  return out;
}

double SparseFrequencyEvaluator::SigmaMax(double w) const {
  const Value v = Evaluate(w);
  return v.pole ? kInf : SigmaMaxOf(v.g);
}

std::pair<double, double> SparseFrequencyEvaluator::ModeRateEstimates() const {
  Eigen::VectorXd e_diag = Eigen::VectorXd::Ones(n_);
  if (system_.has_descriptor()) {
    for (int k = 0; k < system_.E.outerSize(); ++k)
      for (SparseMatrixd::InnerIterator it(system_.E, k); it; ++it)
        if (it.row() != it.col())
          throw std::invalid_argument("the automatic band needs a diagonal descriptor E: give the band (--from-rad-s and --to-rad-s)");
    e_diag = Eigen::VectorXd(system_.E.diagonal());
    if (!(e_diag.cwiseAbs().minCoeff() > 0.0))
      throw std::invalid_argument("the descriptor E has a zero on its diagonal: give the band (--from-rad-s and --to-rad-s)");
  }
  // Gershgorin: every eigenvalue of E^-1 A lies within max_i sum_j |a_ij| / |e_ii| of 0.
  Eigen::VectorXd row_sum = Eigen::VectorXd::Zero(n_);
  for (int k = 0; k < system_.A.outerSize(); ++k)
    for (SparseMatrixd::InnerIterator it(system_.A, k); it; ++it) row_sum(it.row()) += std::abs(it.value());
  double fastest = row_sum.cwiseQuotient(e_diag.cwiseAbs()).maxCoeff();
  // The slowest: inverse iteration with (p E - A) at p = 0 (continuous) or 1 (discrete), whose
  // growth ratio tends to 1 / |p - lambda| for the eigenvalue nearest p.
  const std::complex<double> p = is_discrete() ? 1.0 : 0.0;
  double slowest = 0.0;
  {
    const sparse_lu::Factorization f = pattern_->Factor(Values(p));
    if (f.ok() && f.reciprocal_pivot_growth() > kEps) {
      Eigen::MatrixXcd x = Eigen::MatrixXcd::Ones(n_, 1) / std::sqrt(static_cast<double>(n_));
      double growth = 0.0;
      for (int it = 0; it < 30; ++it) {
        Eigen::MatrixXcd ex = x;
        for (int i = 0; i < n_; ++i) ex(i, 0) *= e_diag(i);
        f.Solve(ex, false);
        growth = ex.norm();
        if (!(growth > 0.0) || !std::isfinite(growth)) break;
        x = ex / growth;
      }
      if (growth > 0.0 && std::isfinite(growth)) slowest = 1.0 / growth;
    }
  }
  if (is_discrete()) {
    // |z - 1| for a pole z near 1 is about |s| Ts: a rate.
    slowest /= sample_time_s_;
    fastest = nyquist_rad_s();
  }
  if (!(slowest > 0.0)) slowest = fastest * 1e-12;  // a pole at p: start far below
  return {std::min(slowest, fastest), fastest};
}

namespace {

// G at every frequency, the frequencies dealt round-robin to the workers. Each value depends on
// its frequency alone (every worker refactors with the one fixed reference pivot order), so
// the result is bit-identical for any number of workers.
std::vector<SparseFrequencyEvaluator::Value> EvaluateAll(const SparseFrequencyEvaluator& ev,
                                                         const std::vector<double>& w, int threads) {
  for (double f : w) (void)ev.PointAt(f);  // a bad frequency throws before any worker starts
  std::vector<SparseFrequencyEvaluator::Value> out(w.size());
  const int available = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  const int workers = static_cast<int>(std::clamp<std::size_t>(static_cast<std::size_t>(std::max(available, 1)), 1, std::max<std::size_t>(w.size(), 1)));
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(workers));
  auto work = [&](int t) {
    try {
      for (std::size_t k = static_cast<std::size_t>(t); k < w.size(); k += static_cast<std::size_t>(workers)) out[k] = ev.Evaluate(w[k]);
    } catch (...) {
      errors[static_cast<std::size_t>(t)] = std::current_exception();
    }
  };
  {
    std::vector<std::jthread> pool;
    for (int t = 1; t < workers; ++t) pool.emplace_back(work, t);
    work(0);
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return out;
}

}  // namespace

robustness::FrequencyResponseResult SparseFrequencyResponse(const SparseStateSpace& system,
                                                            const std::vector<double>& w, int threads) {
  const SparseFrequencyEvaluator ev(system);
  std::vector<SparseFrequencyEvaluator::Value> values = EvaluateAll(ev, w, threads);
  robustness::FrequencyResponseResult r;
  r.method = "sparse_lu/klu";
  r.num_states = ev.num_states();
  r.sample_time_s = system.sample_time_s;
  r.frequency_rad_s = w;
  const int p = ev.num_outputs(), m = ev.num_inputs();
  for (int i = 0; i < p; ++i)
    for (int j = 0; j < m; ++j) r.channels.push_back({i, j, {}, {}, {}});
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (values[k].pole) r.pole_hits.push_back(static_cast<int>(k));
    r.response.push_back(std::move(values[k].g));
  }
  for (auto& c : r.channels) {
    std::vector<double> principal;
    for (std::size_t k = 0; k < w.size(); ++k) {
      const std::complex<double> g = r.response[k](c.output, c.input);
      const double mag = std::isfinite(g.real()) && std::isfinite(g.imag()) ? std::abs(g) : kInf;
      c.magnitude.push_back(mag);
      c.magnitude_db.push_back(20.0 * std::log10(mag));
      // No phase where the gain is infinite or has underflowed to zero.
      principal.push_back(std::isfinite(mag) && mag > 0.0 ? std::arg(g) * 180.0 / std::numbers::pi
                                                          : std::numeric_limits<double>::quiet_NaN());
    }
    c.phase_deg = robustness::UnwrapPhaseDeg(principal);
  }
  r.evaluations = static_cast<long>(w.size());
  r.status = robustness::AnalysisStatus::kConverged;
  return r;
}

robustness::SigmaResponse SparseSingularValues(const SparseStateSpace& system, const std::vector<double>& w,
                                               int threads) {
  const SparseFrequencyEvaluator ev(system);
  robustness::SigmaResponse r;
  r.frequency_rad_s = w;
  const int k = std::min(ev.num_inputs(), ev.num_outputs());
  for (const SparseFrequencyEvaluator::Value& v : EvaluateAll(ev, w, threads)) {
    Eigen::VectorXd sv = Eigen::VectorXd::Constant(k, kInf);
    if (!v.pole) {
      const lapack::Svd svd = lapack::SingularValueDecomposition(v.g, false);
      sv = svd.ok ? svd.values : Eigen::VectorXd::Constant(k, std::numeric_limits<double>::quiet_NaN());
    }
    r.singular_values.push_back(sv);
    r.condition_number.push_back(sv(k - 1) > 0.0 ? sv(0) / sv(k - 1) : kInf);
  }
  return r;
}

std::pair<double, double> SparseAutomaticBand(const SparseStateSpace& system, double margin_decades) {
  const SparseFrequencyEvaluator ev(system);
  const auto [slowest, fastest] = ev.ModeRateEstimates();
  const double scale = std::pow(10.0, margin_decades);
  const double low = slowest / scale;
  double high = std::min(fastest * scale, ev.nyquist_rad_s());
  if (!(high > low)) high = low * 10.0;
  return {low, high};
}

void SparsePeakOptions::Validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("SparsePeakOptions: " + what); };
  if (points_per_decade < 2 || points_per_decade > 10000) fail("points_per_decade must lie within [2, 10000]");
  if (!(margin_decades >= 0.0 && margin_decades <= 6.0)) fail("margin_decades must lie within [0, 6]");
  const bool explicit_band = low_rad_s != 0.0 || high_rad_s != 0.0;
  if (explicit_band && !(low_rad_s > 0.0 && high_rad_s > low_rad_s && std::isfinite(high_rad_s)))
    fail("an explicit band needs 0 < low_rad_s < high_rad_s < inf");
  if (seeds < 0) fail("seeds must be non-negative");
  if (exact_max_states < 0) fail("exact_max_states must be non-negative");
  local.Validate(1);
  exact.Validate();
}

SparsePeakResult SparsePeak(const SparseStateSpace& system, const SparsePeakOptions& options) {
  options.Validate();
  SparsePeakResult out;
  out.stability = CheckSparseStability(system);
  const SparseFrequencyEvaluator ev(system);
  double low = options.low_rad_s, high = options.high_rad_s;
  if (low == 0.0) std::tie(low, high) = SparseAutomaticBand(system, options.margin_decades);
  if (system.is_discrete()) high = std::min(high, ev.nyquist_rad_s());
  const double decades = std::log10(high / low);
  const int points = std::max(2, static_cast<int>(std::ceil(decades * options.points_per_decade)) + 1);
  std::vector<double> w = {0.0};
  for (double f : robustness::LogSpace(low, high, points)) w.push_back(f);
  if (system.is_discrete() && w.back() < ev.nyquist_rad_s()) w.push_back(ev.nyquist_rad_s());
  std::vector<double> value(w.size());
  out.grid.status = robustness::AnalysisStatus::kConverged;
  out.grid.method = "sparse_lu/grid";
  out.grid.value = -kInf;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const SparseFrequencyEvaluator::Value v = ev.Evaluate(w[k]);
    if (v.pole) out.pole_hits.push_back(static_cast<int>(k));
    value[k] = v.pole ? kInf : SigmaMaxOf(v.g);
    if (value[k] > out.grid.value) {
      out.grid.value = value[k];
      out.grid.frequency_rad_s = w[k];
    }
  }
  out.grid_points = static_cast<int>(w.size());
  out.grid.evaluations = static_cast<long>(w.size());
  out.grid.band_low_rad_s = 0.0;
  out.grid.band_high_rad_s = w.back();
  out.grid.bound = robustness::PeakBound::kLowerBound;
  if (!out.pole_hits.empty()) {
    out.grid.status = robustness::AnalysisStatus::kUnstable;
    out.grid.message = "(s E - A) is singular at a grid frequency: a pole on the stability boundary, the norm is infinite";
    out.refined = out.peak = out.grid;
    return out;
  }
  const std::function<double(double)> f = [&](double frequency) { return ev.SigmaMax(frequency); };
  GridRefinement r = RefineGridMaxima(f, w, value, low, w.back(), out.grid, options.seeds, options.local);
  out.refined = std::move(r.refined);
  out.refined.method = "sparse_lu/grid+nlopt";
  out.refinements = std::move(r.refinements);
  out.peak = out.refined;
  out.peak.message = "a lower bound on the H-infinity norm: the largest sigma_max(G) found over w = 0 and " +
                     std::to_string(points) + " points of [" + std::to_string(low) + ", " + std::to_string(w.back()) +
                     "] rad/s, refined by NLopt";
  if (system.num_states() <= options.exact_max_states) {
    robustness::HinfNormOptions exact = options.exact;
    exact.initial_frequencies_rad_s.push_back(out.refined.frequency_rad_s);
    out.exact = robustness::HinfNorm(ToDense(system), exact);
    if (out.exact.status == robustness::AnalysisStatus::kConverged || out.exact.status == robustness::AnalysisStatus::kUnstable)
      out.peak = robustness::PeakFromExact(out.exact);
    else
      out.peak.status = out.exact.status;
  }
  return out;
}

}  // namespace galata

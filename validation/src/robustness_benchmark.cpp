#include "galata/validation/robustness_benchmark.hpp"

#include <chrono>
#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "format.hpp"
#include "loops.hpp"
#include "galata/analyses/loops.hpp"
#include "galata/analyses/multiloop_disk_margin.hpp"
#include "galata/analyses/sparse_cases.hpp"
#include "galata/analyses/sparse_systems.hpp"
#include "galata/reporting/json.hpp"
#include "galata/robustness/disk_margin.hpp"
#include "galata/robustness/hinf_norm.hpp"
#include "galata/robustness/margins.hpp"
#include "galata/validation/measurements.hpp"

namespace galata::validation {

namespace {

namespace rb = galata::robustness;

constexpr const char* kSeiler = "Seiler, Packard & Gahinet, IEEE CSM 40(5) 2020";
constexpr const char* kSkogestad = "Skogestad & Postlethwaite 2005, Ex. 3.8";
constexpr const char* kClosedForm = "closed form";
constexpr const char* kDoyle = "Doyle, IEEE TAC 23(4) 1978";
constexpr const char* kMathWorks = "MathWorks Robust Control Toolbox, diskmargin reference page";

// What one analysis gives: its value, status and method.
struct Outcome {
  double value = 0.0;
  std::string status, method;
};

// A closed form is held to 1e-9; a printed figure to half a unit in its last place.
constexpr double kClosedFormTolerance = 1e-9;
double PrintedTolerance(double printed, int decimals) { return 0.5 * std::pow(10.0, -decimals) / std::abs(printed); }

BenchmarkRow Finish(BenchmarkRow r, const Outcome& o, double relative_error, double tolerance, int figures) {
  r.value = Sig(o.value, figures);
  r.relative_error = relative_error;
  r.tolerance = tolerance;
  r.agrees = std::isfinite(relative_error) && relative_error <= tolerance;
  r.status = o.status;
  r.method = o.method;
  return r;
}

BenchmarkRow Run(const std::string& case_name, const std::string& analysis, double reference, const std::string& reference_text,
                 const std::string& source, const std::function<Outcome()>& run, int figures = 10,
                 double tolerance = kClosedFormTolerance) {
  const auto start = std::chrono::steady_clock::now();
  const Outcome o = run();
  BenchmarkRow r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.case_name = case_name;
  r.analysis = analysis;
  r.reference = reference_text.empty() ? Sig(reference, figures) : reference_text;
  r.source = source;
  return Finish(r, o, std::abs(o.value - reference) / std::abs(reference), tolerance, figures);
}

// Against a published bracket [low, high] printed to `decimals` places (a tool's own lower and
// upper bounds): the error is the distance outside it, relative to the bracket.
BenchmarkRow RunBracket(const std::string& case_name, const std::string& analysis, double low, double high, int decimals,
                        const std::string& source, const std::function<Outcome()>& run) {
  const auto start = std::chrono::steady_clock::now();
  const Outcome o = run();
  BenchmarkRow r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.case_name = case_name;
  r.analysis = analysis;
  r.reference = "[" + Sig(low, 6) + ", " + Sig(high, 6) + "] (its bounds)";
  r.source = source;
  const double outside = o.value < low ? low - o.value : o.value > high ? o.value - high : 0.0;
  return Finish(r, o, outside / low, PrintedTolerance(low, decimals), 6);
}

Outcome Multiloop(const StateSpace& loop);

// The satellite of the MathWorks page with the static controller [1 -2; 0 1], broken at the
// plant outputs (L = P C); `c12` is C(1,2) of the plant (10 on the current page, 8 on an
// earlier version of it).
Outcome MathWorksSatellite(double c12) {
  StateSpace k;
  k.A = Eigen::MatrixXd::Zero(0, 0);
  k.B = Eigen::MatrixXd::Zero(0, 2);
  k.C = Eigen::MatrixXd::Zero(2, 0);
  k.D = (Eigen::MatrixXd(2, 2) << 1, -2, 0, 1).finished();
  return Multiloop(LoopAt(Satellite(c12), k, BreakPoint::kOutput));
}

Outcome DiskGain(const StateSpace& loop, double skew, bool upper) {
  const rb::DiskMarginResult d = rb::DiskMargin(loop, skew);
  return {upper ? d.gain_max : d.gain_min, rb::ToString(d.status), d.norm.method};
}

Outcome GainMargin(const StateSpace& loop) {
  const rb::MarginReport m = rb::StabilityMargins(loop);
  return {m.gain_margin, rb::ToString(m.status), m.method};
}
Outcome PhaseMargin(const StateSpace& loop) {
  const rb::MarginReport m = rb::StabilityMargins(loop);
  return {m.phase_margin_deg, rb::ToString(m.status), m.method};
}
Outcome DelayMargin(const StateSpace& loop) {
  const rb::MarginReport m = rb::StabilityMargins(loop);
  return {m.delay_margin_s, rb::ToString(m.status), m.method};
}
Outcome GainInterval(const StateSpace& loop, bool upper) {
  const rb::MarginReport m = rb::StabilityMargins(loop);
  return {upper ? m.upper_gain_margin : m.lower_gain_margin, rb::ToString(m.status), m.method};
}
Outcome DiskAlpha(const StateSpace& loop) {
  const rb::DiskMarginResult d = rb::DiskMargin(loop);
  return {d.alpha, rb::ToString(d.status), d.norm.method};
}
Outcome Hinf(const StateSpace& s) {
  const rb::HinfNormResult h = rb::HinfNorm(s);
  return {h.norm, rb::ToString(h.status), h.method};
}
Outcome Multiloop(const StateSpace& loop) {
  const MultiloopDiskMarginResult r = MultiloopDiskMargin(loop);
  return {r.alpha_lower, rb::ToString(r.status), r.method + " (mu gap " + Sig(r.relative_gap, 2) + ")"};
}
Outcome SparseNorm(const SparseStateSpace& s) {
  const SparsePeakResult p = SparsePeak(s);
  return {p.peak.value, std::string(rb::ToString(p.peak.status)) + ", " + rb::ToString(p.peak.bound), p.peak.method};
}

// Doyle's LQG example (IEEE TAC 23(4), 1978): x' = [1 1; 0 1] x + [0; 1] u, y = [1 0] x, the
// full-state gain F = f [1 1] and the Kalman gain L = d [1; 1] (f = 2 + sqrt(4 + q), d = 2 +
// sqrt(4 + sigma)), the loop broken at the plant input: L = K P with K = F (sI - A + BF + LC)^-1 L.
StateSpace DoyleLqgLoop(double f, double d) {
  StateSpace p;
  p.A = (Eigen::MatrixXd(2, 2) << 1, 1, 0, 1).finished();
  p.B = (Eigen::MatrixXd(2, 1) << 0, 1).finished();
  p.C = (Eigen::MatrixXd(1, 2) << 1, 0).finished();
  p.D = Eigen::MatrixXd::Zero(1, 1);
  const Eigen::MatrixXd fk = f * Eigen::MatrixXd::Ones(1, 2), lk = d * Eigen::MatrixXd::Ones(2, 1);
  StateSpace k;
  k.A = p.A - p.B * fk - lk * p.C;
  k.B = lk;
  k.C = fk;
  k.D = Eigen::MatrixXd::Zero(1, 1);
  return LoopAt(p, k, BreakPoint::kInput);
}

// ---- Margins from their definitions, for loops without a closed form ----
// None of these uses a crossing, a level set or a frequency response: only the closed-loop
// eigenvalues of a SISO loop L under negative feedback through a complex gain g,
// A - g B (1 + g D)^-1 C.
double ClosedLoopAbscissa(const StateSpace& l, std::complex<double> g) {
  using Cd = std::complex<double>;
  const Cd den = Cd(1.0) + g * l.D(0, 0);
  const Eigen::MatrixXcd a = l.A.cast<Cd>() - (g / den) * (l.B.cast<Cd>() * l.C.cast<Cd>());
  return Eigen::ComplexEigenSolver<Eigen::MatrixXcd>(a, false).eigenvalues().real().maxCoeff();
}

// The least t in (0, t_max) where abscissa(t) reaches 0: a grid of `points`, then bisection to
// the last bit; +inf when the grid sees no sign change.
template <class F>
double FirstInstability(F abscissa, double t_max, int points) {
  double lo = 0.0;
  for (int k = 1; k <= points; ++k) {
    const double t = t_max * k / points;
    if (abscissa(t) < 0.0) {
      lo = t;
      continue;
    }
    double hi = t;
    for (int it = 0; it < 200 && hi - lo > 2e-16 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (abscissa(mid) < 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  return std::numeric_limits<double>::infinity();
}

// Phase margin, degrees: the least phase lag e^{-j phi} that puts a closed-loop pole on the axis.
double PhaseMarginByDefinition(const StateSpace& l) {
  return FirstInstability([&](double phi) { return ClosedLoopAbscissa(l, std::polar(1.0, -phi)); }, std::numbers::pi, 3600) * 180.0 /
         std::numbers::pi;
}

// Disk margin (skew 0): the least |delta| for which f = (1 + delta/2)/(1 - delta/2) destabilises,
// over the directions of delta (a 720-point scan, then golden-section refinement of the worst).
double DiskMarginByDefinition(const StateSpace& l) {
  auto radius = [&](double theta) {
    return FirstInstability([&](double r) {
      const std::complex<double> delta = std::polar(r, theta);
      return ClosedLoopAbscissa(l, (1.0 + 0.5 * delta) / (1.0 - 0.5 * delta));
    }, 2.0 * (1.0 - 1e-12), 400);
  };
  const int scan = 720;
  double worst = std::numeric_limits<double>::infinity(), at = 0.0;
  for (int k = 0; k < scan; ++k) {
    const double theta = 2.0 * std::numbers::pi * k / scan, r = radius(theta);
    if (r < worst) {
      worst = r;
      at = theta;
    }
  }
  const double step = 2.0 * std::numbers::pi / scan;
  double refined_at = 0.0;
  return -GoldenMaximum([&](double theta) { return -radius(theta); }, at - step, at + step, &refined_at);
}

// The NT-33A bank-angle loop of examples/nt33a-bank-loop-margins: 0.5 phi / aileron at the
// trim of Nt33aChain, negative unit feedback.
StateSpace Nt33aBankLoop() {
  return BuildLoop(Nt33aChain().lateral, {"bank", {"aileron_rad"}, {"phi_rad"}, 0.5, FeedbackSign::kNegative, {}});
}

// 1 / max_w mu(S - I/2) of the satellite, from mu's closed form.
double SatelliteAlpha() {
  double at = 0.0;
  return 1.0 / GoldenMaximum(SatelliteMu, 0.0, 1.0, &at);
}

double LargerEigenvalue(const Eigen::MatrixXd& g) { return LargerEigenvalue2x2(g(0, 0), g(0, 1), g(1, 1)); }

}  // namespace

std::vector<BenchmarkRow> RunRobustnessBenchmark() {
  std::vector<BenchmarkRow> rows;
  // SISO loops with exact margins.
  const StateSpace lag3 = Companion({2.0}, {1.0, 3.0, 3.0, 1.0});  // 2 / (s + 1)^3
  rows.push_back(Run("2/(s+1)^3", "gain margin", 4.0, "4 at sqrt(3) rad/s", kClosedForm, [&] { return GainMargin(lag3); }));
  // Phase margin: |L| = 1 at w = sqrt(2^(2/3) - 1); PM = 180 - 3 atan(w).
  const double wc = std::sqrt(std::pow(2.0, 2.0 / 3.0) - 1.0);
  rows.push_back(Run("2/(s+1)^3", "phase margin, deg", 180.0 - 3.0 * std::atan(wc) * 180.0 / std::numbers::pi, "",
                     kClosedForm, [&] { return PhaseMargin(lag3); }));
  // Non-minimum phase: 0.5 (1 - s) / (s (s + 1)): phase crossover at 1 rad/s where |L| = 0.5.
  const StateSpace nmp = Companion({-0.5, 0.5}, {1.0, 1.0, 0.0});
  rows.push_back(Run("0.5(1-s)/(s(s+1))", "gain margin", 2.0, "2 at 1 rad/s", kClosedForm, [&] { return GainMargin(nmp); }));
  // Discrete: 0.5 / (z - 1), Ts = 0.1 s: the closed-loop pole 1 - k leaves the unit circle at k = 2.
  const StateSpace discrete = Scalar(1.0, 1.0, 0.5, 0.0, 0.1);
  rows.push_back(Run("0.5/(z-1), Ts = 0.1 s", "gain margin", 4.0, "4 at pi/Ts", kClosedForm, [&] { return GainMargin(discrete); }));
  // Its delay margin: the phase margin over the crossover frequency.
  rows.push_back(Run("2/(s+1)^3", "delay margin, s", (std::numbers::pi - 3.0 * std::atan(wc)) / wc, "", kClosedForm,
                     [&] { return DelayMargin(lag3); }));
  // Time-delay-limited: 50/s has 90 deg of phase margin but crosses over at 50 rad/s, so a delay of
  // pi/100 s (31 ms) destabilises it.
  const StateSpace fast_integrator = Scalar(0.0, 1.0, 50.0, 0.0);
  rows.push_back(Run("50/s", "delay margin, s", std::numbers::pi / 100.0, "pi/100", kClosedForm,
                     [&] { return DelayMargin(fast_integrator); }));
  // Conditionally stable: 300 (s+1)^2 / (s^3 (s+10)^2). Its phase -270 + 2 atan(w) - 2 atan(w/10)
  // is -180 where w^2 - 9 w + 10 = 0: the gain may fall to 1/|L(j w1)| or rise to 1/|L(j w2)|.
  const StateSpace conditional = Companion({300.0, 600.0, 300.0}, {1.0, 20.0, 100.0, 0.0, 0.0, 0.0});
  auto inverse_gain = [](double w) { return w * w * w * (w * w + 100.0) / (300.0 * (1.0 + w * w)); };
  const double w1 = (9.0 - std::sqrt(41.0)) / 2.0, w2 = (9.0 + std::sqrt(41.0)) / 2.0;
  rows.push_back(Run("300(s+1)^2/(s^3(s+10)^2)", "lower gain margin", inverse_gain(w1), "", kClosedForm,
                     [&] { return GainInterval(conditional, false); }));
  rows.push_back(Run("300(s+1)^2/(s^3(s+10)^2)", "upper gain margin", inverse_gain(w2), "", kClosedForm,
                     [&] { return GainInterval(conditional, true); }));
  // Doyle's LQG loop with q = sigma = 60 (f = d = 10): the characteristic polynomial with a gain m
  // at the plant input is s^4 + 16 s^3 + 66 s^2 + (200 m - 184) s + 101 - 100 m; Routh-Hurwitz
  // gives stability exactly for (97 - 8 sqrt(85))/25 < m < 1 + 1/(d f) = 1.01. No guaranteed margin.
  rows.push_back(Run("Doyle 1978 LQG, q = sigma = 60, at the plant input", "upper gain margin", 1.01, "1 + 1/(df) = 1.01",
                     kDoyle + std::string("; Routh-Hurwitz, ") + kClosedForm, [] { return GainInterval(DoyleLqgLoop(10.0, 10.0), true); }));
  rows.push_back(Run("Doyle 1978 LQG, q = sigma = 60, at the plant input", "lower gain margin", (97.0 - 8.0 * std::sqrt(85.0)) / 25.0,
                     "(97 - 8 sqrt(85))/25", kDoyle + std::string("; Routh-Hurwitz, ") + kClosedForm,
                     [] { return GainInterval(DoyleLqgLoop(10.0, 10.0), false); }));
  // Lightly damped: w^2 / (s^2 + 2 zeta w s + w^2), zeta = 0.01: peak 1 / (2 zeta sqrt(1 - zeta^2)).
  const StateSpace resonance = Companion({4.0}, {1.0, 0.04, 4.0});
  rows.push_back(Run("resonance, zeta = 0.01", "H-infinity norm", 1.0 / (2 * 0.01 * std::sqrt(1 - 1e-4)), "", kClosedForm,
                     [&] { return Hinf(resonance); }));
  // The disk-margin example of Seiler et al.
  rows.push_back(Run("25/(s^3+10s^2+10s+10)", "disk margin alpha", 0.4581, "0.4581", std::string(kSeiler) + "; " + kMathWorks,
                     [] { return DiskAlpha(TutorialLoop()); }, 4, PrintedTolerance(0.4581, 4)));
  // Its disk-based gain ranges at three skews, as the MathWorks page prints them.
  const struct {
    double skew, low, high;
  } ranges[] = {{-2.0, 0.4013, 1.3745}, {-1.0, 0.5136, 1.4864}, {0.0, 0.6273, 1.5942}, {2.0, 0.7717, 1.7247}};
  for (const auto& g : ranges) {
    const std::string what = "disk gain range at skew " + Sig(g.skew, 2);
    rows.push_back(Run("25/(s^3+10s^2+10s+10)", what + ", lower end", g.low, Sig(g.low, 4), kMathWorks,
                       [&] { return DiskGain(TutorialLoop(), g.skew, false); }, 4, PrintedTolerance(g.low, 4)));
    rows.push_back(Run("25/(s^3+10s^2+10s+10)", what + ", upper end", g.high, Sig(g.high, 5), kMathWorks,
                       [&] { return DiskGain(TutorialLoop(), g.skew, true); }, 5, PrintedTolerance(g.high, 4)));
  }
  // The NT-33A's bank-angle loop, against the margins' definitions (closed-loop eigenvalues).
  constexpr const char* kDefinition = "definition: closed-loop eigenvalues under the perturbation";
  rows.push_back(Run("NT-33A bank loop, 0.5 phi/aileron", "phase margin, deg", PhaseMarginByDefinition(Nt33aBankLoop()), "", kDefinition,
                     [] { return PhaseMargin(Nt33aBankLoop()); }));
  rows.push_back(Run("NT-33A bank loop, 0.5 phi/aileron", "disk margin alpha", DiskMarginByDefinition(Nt33aBankLoop()), "", kDefinition,
                     [] { return DiskAlpha(Nt33aBankLoop()); }));
  // The spinning satellite: loop at a time and simultaneous.
  rows.push_back(Run("spinning satellite, unit feedback", "multiloop disk margin alpha", SatelliteAlpha(), "", std::string(kSkogestad) + "; mu in " + kClosedForm,
                     [] { return Multiloop(Satellite()); }));
  rows.push_back(Run("spinning satellite, unit feedback", "least loop-at-a-time disk margin", 2.0, "2 (each loop 1/s)", kClosedForm, [] {
    double least = std::numeric_limits<double>::infinity();
    std::string status, method;
    for (const auto& d : rb::LoopAtATimeDiskMargins(Satellite())) {
      if (d.alpha < least) {
        least = d.alpha;
        status = rb::ToString(d.status);
        method = d.norm.method;
      }
    }
    return Outcome{least, status, method};
  }));
  // The MathWorks page's controller: its bounds on the multiloop margin bracket galata's.
  rows.push_back(RunBracket("spinning satellite, C = [1 -2; 0 1], at the outputs", "multiloop disk margin alpha", 0.3754, 0.3762, 4,
                            kMathWorks, [] { return MathWorksSatellite(10.0); }));
  rows.push_back(RunBracket("satellite variant c = [1 8; -10 1], C = [1 -2; 0 1]", "multiloop disk margin alpha", 0.4890, 0.4899, 4,
                            std::string(kMathWorks) + " (an earlier version)", [] { return MathWorksSatellite(8.0); }));
  // A 3x3 discrete loop, diag(k_i / (z - 1)) with Ts = 0.1 s: each channel's |S - 1/2| peaks at
  // z = -1, alpha(k) = 2 (2 - k) / (2 + k), and simultaneous perturbations of decoupled channels
  // are no worse than the worst channel's: alpha = alpha(1.2) = 0.5.
  rows.push_back(Run("diag(0.5, 0.8, 1.2)/(z-1), Ts = 0.1 s", "multiloop disk margin alpha", 0.5, "0.5 (the k = 1.2 channel)", kClosedForm, [] {
    StateSpace l;
    l.A = Eigen::MatrixXd::Identity(3, 3);
    l.B = Eigen::MatrixXd::Identity(3, 3);
    l.C = Eigen::Vector3d(0.5, 0.8, 1.2).asDiagonal();
    l.D = Eigen::MatrixXd::Zero(3, 3);
    l.sample_time_s = 0.1;
    return Multiloop(l);
  }));
  // Large sparse systems.
  for (int n : {10000, 100000}) {
    const std::vector<int> sites = {n / 5, 7 * n / 10};
    rows.push_back(Run("heat equation, n = " + std::to_string(n), "H-infinity norm (sparse)",
                       LargerEigenvalue(sparse_cases::HeatEquationStaticGain(n, sites)), "", "sigma_max(G(0)), " + std::string(kClosedForm),
                       [&] { return SparseNorm(sparse_cases::HeatEquation(n, sites)); }));
  }
  rows.push_back(Run("heat equation, n = 100000", "G_11(j 1) (sparse LU)",
                     std::abs(sparse_cases::HeatEquationResponse(100000, {20000, 70000}, {0.0, 1.0})(0, 0)), "",
                     "modal sum, " + std::string(kClosedForm), [] {
                       const SparseFrequencyEvaluator ev(sparse_cases::HeatEquation(100000, {20000, 70000}));
                       return Outcome{std::abs(ev.Evaluate(1.0).g(0, 0)), "converged", "sparse_lu/klu"};
                     }));
  rows.push_back(Run("Penzl FOM, n = 1006", "H-infinity norm (sparse)", [] {
    double best = 0.0;
    for (double a : {100.0, 200.0, 400.0}) {
      double at = 0.0;
      best = std::max(best, GoldenMaximum([](double w) { return std::abs(sparse_cases::PenzlFomResponse({0.0, w})); }, a - 5.0, a + 5.0, &at));
    }
    return best;
  }(), "", "Penzl, Linear Algebra Appl. 415 (2006); " + std::string(kClosedForm), [] { return SparseNorm(sparse_cases::PenzlFom()); }));
  rows.push_back(Run("spring chain, 100 masses (descriptor)", "static gain G(0) (sparse LU)", 1.0, "1 (N / k)", kClosedForm, [] {
    const SparseFrequencyEvaluator ev(sparse_cases::SpringChain(100, 1.0, 100.0, 20.0));
    return Outcome{std::abs(ev.Evaluate(0.0).g(0, 0)), "converged", "sparse_lu/klu"};
  }));
  return rows;
}

std::string RenderRobustnessBenchmark(const std::vector<BenchmarkRow>& rows, BenchmarkFormat format, bool include_timing) {
  std::ostringstream out;
  if (format == BenchmarkFormat::kJson) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : rows) {
      nlohmann::json row = {{"case", r.case_name}, {"analysis", r.analysis}, {"reference", r.reference}, {"source", r.source},
                            {"value", r.value},    {"relative_error", r.relative_error}, {"tolerance", r.tolerance}, {"agrees", r.agrees},
                            {"status", r.status}, {"method", r.method}};
      if (include_timing) row["seconds"] = r.seconds;
      j.push_back(row);
    }
    out << reporting::Document({{"rows", j}}) << "\n";
    return out.str();
  }
  if (format == BenchmarkFormat::kCsv) {
    std::vector<std::string> header = {"case", "analysis", "reference", "source", "value", "relative_error", "tolerance", "agrees", "status", "method"};
    if (include_timing) header.push_back("seconds");
    out << reporting::CsvRow(header);
    for (const auto& r : rows) {
      std::vector<std::string> f = {r.case_name,       r.analysis, r.reference, r.source, r.value, reporting::CsvNum(r.relative_error),
                                    reporting::CsvNum(r.tolerance), r.agrees ? "true" : "false", r.status, r.method};
      if (include_timing) f.push_back(reporting::CsvNum(r.seconds));
      out << reporting::CsvRow(f);
    }
    return out.str();
  }
  out << "# Robustness benchmark\n\n"
         "Generated by `galata --omit-timing bench robustness --format markdown` (checked by a test; the time column\n"
         "appears without `--omit-timing`). Each row is one analysis of one case against a closed form or a published\n"
         "figure, never against galata's own output. The relative error is |galata - reference| / |reference| (for a\n"
         "published bracket, the distance outside it); a row agrees when that is within 1e-9 for a closed form, or\n"
         "within half a unit in the last printed place for a published figure.\n"
         "Sparse rows take the sparse route (ADR 0013); their H-infinity norms are lower bounds, labelled so.\n\n";
  int agreeing = 0;
  for (const auto& r : rows) agreeing += r.agrees ? 1 : 0;
  out << std::to_string(agreeing) << " of " << std::to_string(rows.size()) << " rows agree.\n\n";
  out << "| case | analysis | reference | source | galata | relative error | agrees | status | method |" << (include_timing ? " time, s |" : "") << "\n";
  out << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |" << (include_timing ? " --- |" : "") << "\n";
  for (const auto& r : rows) {
    out << "| " << r.case_name << " | " << r.analysis << " | " << r.reference << " | " << r.source << " | " << r.value << " | "
        << Sig(r.relative_error, 2) << " | " << (r.agrees ? "yes" : "**no**") << " | " << r.status << " | " << r.method << " |";
    if (include_timing) out << " " << Sig(r.seconds, 3) << " |";
    out << "\n";
  }
  return out.str();
}

}  // namespace galata::validation

// Validation cases at the edges of the robustness numerics (loops that do not roll off, extreme
// scales, stability within rounding, discrete integrators) and of determinism across builds.
#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "areas.hpp"
#include "format.hpp"
#include "loops.hpp"
#include "galata/robustness/hinf_norm.hpp"
#include "galata/robustness/margins.hpp"
#include "galata/robustness/stability.hpp"

namespace galata::validation {

namespace {

namespace rb = galata::robustness;
using Complex = std::complex<double>;

// The root of 1 + L(s) e^{-s tau} with L = (2s + 3)/(s + 1) reached by Newton from s0.
Complex DelayedRoot(double tau, Complex s0) {
  Complex s = s0;
  for (int it = 0; it < 100; ++it) {
    const Complex e = std::exp(-s * tau);
    const Complex f = (s + 1.0) + (2.0 * s + 3.0) * e;
    const Complex df = 1.0 + (2.0 - tau * (2.0 * s + 3.0)) * e;
    s -= f / df;
  }
  return s;
}

// K (z - a)^2 / (z - 1)^3 at Ts = 0.01 s realised as sampled integrators in series.
StateSpace IntegratorChain() {
  const double t = 0.01, k = 0.02, e = 1.0 - 0.992;
  StateSpace s;
  s.sample_time_s = t;
  s.A.setIdentity(3, 3);
  s.A(0, 1) = s.A(1, 2) = t;
  s.B = Eigen::Vector3d(0.0, 0.0, 1.0);
  s.C = Eigen::RowVector3d(k * e * e / (t * t), 2.0 * k * e / t, k);
  s.D = Eigen::MatrixXd::Zero(1, 1);
  return s;
}

}  // namespace

std::vector<Case> EdgeCases() {
  std::vector<Case> cases;
  {
    Case c;
    c.id = "robustness.margins.no_rolloff";
    c.title = "Margins of loops whose gain does not roll off (|D| >= 1)";
    c.reference = "Closed form: the roots of the delayed loop 1 + L(s) e^{-s tau} = 0 (ADR 0004)";
    c.status = Status::kValidated;
    c.summary =
        "For |D| > 1 any delay destabilises the loop: the delayed loop has roots near Re s = ln|D| / tau > 0, "
        "found here by Newton's method, so the delay margin is 0. For |D| = 1 the gain crossover at infinite "
        "frequency has phase margin 180 deg and delay margin 0 (the delayed loop's roots approach the axis). "
        "For |L| = 1 at every frequency, the phase margin is the least over the axis: 180 deg for L = 1, 0 where an "
        "all-pass loop reaches -1. Before, L = 2 + 1/(s + 1) was reported with an infinite delay margin.";
    c.tests = {"LoopsThatDoNotRollOff.AFeedthroughAboveOneLeavesNoDelayMargin",
               "LoopsThatDoNotRollOff.AUnitFeedthroughIsAGainCrossoverAtInfiniteFrequency",
               "LoopsThatDoNotRollOff.AUnitLoopHasPhaseMarginOneEightyAndDelayMarginZero",
               "LoopsThatDoNotRollOff.AnAllPassLoopHasPhaseMarginZeroWhereItReachesMinusOne"};
    c.measure = [] {
      const rb::MarginReport r = rb::StabilityMargins(Scalar(-1.0, 1.0, 1.0, 2.0));
      double smallest = std::numeric_limits<double>::infinity();
      for (double tau : {1e-3, 0.1, 1.0, 10.0})
        smallest = std::min(smallest, DelayedRoot(tau, {std::log(2.0) / tau, 21.0 * std::numbers::pi / tau}).real() * tau);
      const rb::MarginReport unit = rb::StabilityMargins(Scalar(-1.0, 1.0, 0.0, 1.0));
      return std::vector<Figure>{
          {"L = 2 + 1/(s + 1): delay margin", Sig(r.delay_margin_s, 3) + " s", "0", r.delay_margin_s == 0.0 ? "exact" : "WRONG"},
          {"smallest Re(s) tau of a delayed root, tau = 1e-3 to 10 s", Sig(smallest, 4), "ln 2 = 0.6931 as |s| -> inf",
           smallest > 0.0 ? "destabilised" : "NOT destabilised"},
          {"L = 1 (a state that cancels): phase / delay margin",
           Sig(unit.phase_margin_deg, 4) + " deg / " + Sig(unit.delay_margin_s, 3) + " s", "180 deg / 0", ""}};
    };
    cases.push_back(c);
  }
  {
    Case c;
    c.id = "robustness.stability.certified";
    c.title = "Stability decided with eigenvalue error bounds, at every scale double allows";
    c.reference = "LAPACK Users' Guide, 3rd ed., sec. 4.8 (eigenvalue error bounds); L. Elsner, Linear Algebra Appl. "
                  "71, 1985 (spectral variation); ADR 0004";
    c.status = Status::kValidated;
    c.summary =
        "A pole is stable or unstable only when its distance to the boundary exceeds its error bound (exact for an "
        "eigenvalue the balancing isolates); otherwise the verdict is not_certified with the figures. Continuous "
        "systems far from unit scale are evaluated in a frequency scaled by a power of four. The stable lag "
        "2e155/(s + 1e155), called unstable before, has H-infinity norm 2 and phase margin 120 deg at sqrt(3) 1e155 "
        "rad/s; poles at -1e-12 and -1e12 are certified stable.";
    c.tests = {"ExtremeScales.AStableLagAtScaleOneE155IsNotCalledUnstable",
               "ExtremeScales.PolesTwentyFourDecadesApartAreCertifiedStable",
               "ExtremeScales.APoleWithinItsErrorBoundOfTheAxisIsNotCertifiedEitherWay",
               "ExtremeScales.ClearlyUnstableAndExactlyMarginalPolesKeepTheirLabels",
               "HinfNorm.AnUndampedPairWithinRoundingOfTheAxisIsNotCertifiedEitherWay"};
    c.measure = [] {
      std::vector<Figure> f;
      for (double scale : {1e155, 1e-155}) {
        const StateSpace loop = Scalar(-scale, 1.0, 2.0 * scale, 0.0);
        const rb::HinfNormResult h = rb::HinfNorm(loop);
        const rb::MarginReport m = rb::StabilityMargins(loop);
        const double w = m.phase_margins.empty() ? std::nan("") : m.phase_margins[0].frequency_rad_s;
        f.push_back({"2a/(s + a), a = " + Sig(scale, 3) + ": norm error / crossover error",
                     Sig(Rel(h.norm, 2.0), 2) + " / " + Sig(Rel(w, std::sqrt(3.0) * scale), 2), "2 / sqrt(3) a",
                     rb::ToString(h.status)});
      }
      Eigen::MatrixXd a = Eigen::Vector2d(-1e-12, -1e12).asDiagonal();
      f.push_back({"diag(-1e-12, -1e12)", rb::ToString(rb::CertifyStability(a, galata::TimeDomain::kContinuous).verdict), "stable", ""});
      return f;
    };
    cases.push_back(c);
  }
  {
    Case c;
    c.id = "robustness.margins.discrete_integrators";
    c.title = "Discrete loops with integrators of order 1 to 3: the pole is not a crossover, the crossovers keep their digits";
    c.reference = "Closed form: crossovers of K (z - a)^(m-1)/(z - 1)^m in 40-digit arithmetic "
                  "(core/robustness/tests/tools/discrete_integrator_references.py)";
    c.status = Status::kValidated;
    c.summary =
        "Discrete loops are evaluated and their crossovers found in the delta form (A - I, eta = 1 - cos w Ts), and a "
        "frequency within a pole's error bound of a pole on the circle is a pole hit, never a crossover. Realised as "
        "integrators in series every crossover of the triple-integrator loop is within 1e-14; in general coordinates "
        "(a rotation) within 1e-13, where a spurious lower gain margin near 1e-16 at 0 rad/s appeared before; in the "
        "companion form of its z-polynomials the lower phase crossover is known to 1e-10 only, the conditioning of "
        "those data.";
    c.tests = {"DiscreteIntegrators.CrossoversNearZEqualsOneKeepTheirDigits",
               "DiscreteIntegrators.InGeneralCoordinatesThePoleIsNotAPhaseCrossover",
               "DiscreteIntegrators.ThePoleAtZEqualsOneIsNotAPhaseCrossover",
               "DiscreteIntegrators.CompanionFormsOfOrderOneToThreeMeetTheirConditioning",
               "PoleHits.APoleOnTheUnitCircleEvaluatedWithinRoundingIsAHit"};
    c.measure = [] {
      const rb::MarginReport r = rb::StabilityMargins(IntegratorChain());
      const double lower = r.gain_margins.empty() ? std::nan("") : r.gain_margins[0].frequency_rad_s;
      const double gm = r.gain_margins.empty() ? std::nan("") : r.gain_margins[0].value;
      const double wc = r.phase_margins.empty() ? std::nan("") : r.phase_margins[0].frequency_rad_s;
      return std::vector<Figure>{
          {"lower phase crossover, relative error", Sig(Rel(lower, 0.8064537982828046694721), 2), "0.80645379828280467 rad/s",
           "gate 1e-14"},
          {"lower gain margin, relative error", Sig(Rel(gm, 0.2040550338711768860363), 2), "0.20405503387117689", ""},
          {"gain crossover, relative error", Sig(Rel(wc, 2.239315479892906013403), 2), "2.2393154798929060 rad/s",
           "gate 1e-14"},
          {"crossovers reported", std::to_string(r.gain_margins.size()) + " phase, " + std::to_string(r.phase_margins.size()) +
                                      " gain", "2 phase (0.81 rad/s and Nyquist), 1 gain", ""}};
    };
    cases.push_back(c);
  }
  cases.push_back(Case{
      "determinism.tier2", "Determinism across builds: two LAPACK/BLAS providers, GCC and Clang",
      "House rule 7; ADR 0002 (docs/adr/0002-determinism.md)", Status::kValidated,
      "Every command's output (trims by the three solvers, linearisation, modes, atmosphere, frequency response, "
      "margins, disk margins, H-infinity norm, singular values, sensitivity, Riccati, LQR) is compared figure by figure "
      "between ATLAS and Debian's reference LAPACK and BLAS; the example programs (and the commands, where the other "
      "build has them) between the GCC release build and the Clang sanitizer build (in CI, ADR 0005). The text must "
      "be identical; a result may differ by 1e-12 relative, a rounding-level figure (below 1e-10) by 1e-14 absolute. "
      "Measured on 2026-12-17: between the providers 9 of 2358 figures differ, the worst by 1.2e-15 relative; "
      "between GCC and Clang none of the 2358 figures of the commands differs, nor any of the 76 of the examples. "
      "Within one build the output stays bit-identical (determinism.tier1).",
      {"DeterminismTier2.TheReferenceLapackAgreesWithTheDefaultProviderWithinTheBounds",
       "DeterminismTier2.AnotherCompilersBuildAgreesWithThisOneWithinTheBounds"},
      {}});
  return cases;
}

}  // namespace galata::validation

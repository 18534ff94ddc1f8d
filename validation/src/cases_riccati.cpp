// Validation cases of the Riccati solvers (galata::riccati) on closed forms, on the CAREX and
// DAREX collections (galata::riccati_collections) and against the optimisation route.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <string>

#include <Eigen/Core>

#include "areas.hpp"
#include "format.hpp"
#include "galata/riccati/care.hpp"
#include "galata/riccati/dare.hpp"
#include "galata/riccati/lqr.hpp"
#include "galata/riccati_collections/benchmark_report.hpp"
#include "galata/riccati_collections/carex.hpp"
#include "galata/riccati_collections/darex.hpp"
#include "galata/riccati_collections/validation_plan.hpp"
#include "galata/validation/riccati_by_optimisation.hpp"

namespace galata::validation {

namespace {

namespace ric = galata::riccati;
using Eigen::MatrixXd;

constexpr const char* kCarexNote =
    "J. Abels and P. Benner, \"CAREX - A Collection of Benchmark Examples for Continuous-Time "
    "Algebraic Riccati Equations (Version 2.0)\", SLICOT Working Note 1999-14; definitions as "
    "implemented in SLICOT BB01AD";
constexpr const char* kDarexNote =
    "J. Abels and P. Benner, \"DAREX - A Collection of Benchmark Examples for Discrete-Time "
    "Algebraic Riccati Equations (Version 2.0)\", SLICOT Working Note 1999-16; definitions as "
    "implemented in SLICOT BB02AD";

MatrixXd M1(double v) { return MatrixXd::Constant(1, 1, v); }

// Runs a collection once per report and summarises it.
struct CollectionSummary {
  int examples = 0, as_expected = 0, solved = 0, refused = 0;
  double worst_residual = 0.0;
  std::string worst_residual_label;
  double worst_residual_over_gate = 0.0;  // normalized residual / the example's gate
  std::string worst_over_gate_label;
  double worst_error = 0.0;
  std::string worst_error_label;
  int with_exact = 0;
  double smallest_margin = 1e300;
  std::string smallest_margin_label;
  std::map<std::string, int> refusals;  // status -> count
  std::map<std::string, double> residual_of;  // label -> normalized residual (solved only)
  std::vector<std::string> unexpected;
};

CollectionSummary Summarise(const std::vector<ric::BenchmarkExample>& set) {
  CollectionSummary s;
  for (const ric::BenchmarkExample& e : set) {
    const ric::BenchmarkRun run = ric::RunBenchmarkExample(e);
    ++s.examples;
    if (run.outcome_as_expected) ++s.as_expected;
    else s.unexpected.push_back(e.label);
    if (!run.result.ok()) {
      ++s.refused;
      ++s.refusals[ric::ToString(run.result.status)];
      continue;
    }
    ++s.solved;
    const double res = run.result.residual;
    s.residual_of[e.label] = res;
    if (res >= s.worst_residual) {
      s.worst_residual = res;
      s.worst_residual_label = e.label;
    }
    const double over = res / ric::ResidualGate(e);
    if (over >= s.worst_residual_over_gate) {
      s.worst_residual_over_gate = over;
      s.worst_over_gate_label = e.label;
    }
    if (run.relative_error) {
      ++s.with_exact;
      if (*run.relative_error >= s.worst_error) {
        s.worst_error = *run.relative_error;
        s.worst_error_label = e.label;
      }
    }
    if (run.result.stability_margin < s.smallest_margin) {
      s.smallest_margin = run.result.stability_margin;
      s.smallest_margin_label = e.label;
    }
  }
  return s;
}

std::vector<Figure> CollectionFigures(const CollectionSummary& s, const std::vector<std::string>& hard) {
  std::vector<Figure> f;
  f.push_back({"examples (defaults, extreme parameters, several sizes)", std::to_string(s.examples), "", ""});
  f.push_back({"outcome the mathematics requires", std::to_string(s.as_expected) + " of " + std::to_string(s.examples),
               "all", s.unexpected.empty() ? "every example" : "NOT: " + s.unexpected.front()});
  std::string refusals;
  for (const auto& [status, count] : s.refusals) refusals += (refusals.empty() ? "" : ", ") + status + " x" + std::to_string(count);
  f.push_back({"solved / refused", std::to_string(s.solved) + " / " + std::to_string(s.refused),
               "refusals only where no stabilising solution exists or it lies below double precision",
               refusals.empty() ? "none refused" : refusals});
  f.push_back({"worst normalized residual (" + s.worst_residual_label + ")", Sig(s.worst_residual, 3),
               "<= its gate: 1e-13 (CAREX 2.2: 1e-12 at e = 1e-8, 1e-10 at e = 1e-12)",
               s.worst_residual <= 1e-13 ? "within 1e-13" : "above 1e-13; within its gate, see the summary"});
  f.push_back({"worst normalized residual / its gate (" + s.worst_over_gate_label + ")",
               // One figure: the ratio is a residual (rounding) over a gate, and its further digits
               // vary with the CPU's math-library variants and the BLAS (ADR 0002).
               Sig(s.worst_residual_over_gate, 1), "<= 1", s.worst_residual_over_gate <= 1.0 ? "within" : "OUTSIDE"});
  if (s.with_exact > 0)
    f.push_back({"worst error against the exact solution (" + s.worst_error_label + ", " +
                     std::to_string(s.with_exact) + " examples with one)",
                 Sig(s.worst_error, 3), "closed form of the collection", "relative, Frobenius"});
  f.push_back({"smallest closed-loop margin of a solved example (" + s.smallest_margin_label + ")",
               Sig(s.smallest_margin, 3), "> 0", s.smallest_margin > 0.0 ? "stable" : "NOT stable"});
  for (const std::string& label : hard) {
    const auto it = s.residual_of.find(label);
    f.push_back({"normalized residual, " + label, it == s.residual_of.end() ? "not solved" : Sig(it->second, 3),
                 "peers: about 1e-6 or a failure", ""});
  }
  return f;
}

std::vector<std::string> Concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::vector<std::string> RouteInstances(const std::string& prefix, const std::vector<std::string>& routes) {
  std::vector<std::string> out;
  for (const auto& r : routes) out.push_back(prefix + "/" + r);
  return out;
}

}  // namespace

std::vector<Case> RiccatiCases() {
  std::vector<Case> cases;
  {
    Case c;
    c.id = "riccati.closed_form";
    c.title = "CARE, DARE and LQR against closed forms";
    c.reference = "Scalar equations solved by the quadratic formula; the double integrator's LQR "
                  "solution X = [sqrt(3) 1; 1 sqrt(3)], K = [1 sqrt(3)] (closed form)";
    c.status = Status::kValidated;
    c.summary =
        "The scalar CARE 2ax - b^2 x^2 / r + q = 0 and the scalar DARE have stabilising roots in closed "
        "form; every route (Hamiltonian Schur, Cayley-transformed Schur, extended pencil QZ, the "
        "structure-preserving doubling and the automatic choice) reproduces them to a few times condition x eps, with the closed-loop pole "
        "a - bK. Cross terms S give the same X as the equivalent problem without them, a descriptor E the "
        "same X as the standard problem. Lqr/DLqr return K, X and the closed-loop poles.";
    c.tests = Concat(
        Concat(RouteInstances("Routes/CareRoutes.ScalarEquationMatchesTheClosedForm",
                              {"Auto", "Hamiltonian", "Pencil", "Doubling"}),
               RouteInstances("Routes/DareRoutes.ScalarEquationMatchesTheClosedForm",
                              {"Auto", "Cayley", "Pencil", "Doubling"})),
        {"Care.DescriptorEqualsTheEquivalentStandardProblem", "Dare.DescriptorEqualsTheEquivalentStandardProblem",
         "Lqr.DoubleIntegratorMatchesTheClosedForm", "Lqr.ClosedLoopPolesAreTheEigenvaluesOfAMinusBK",
         "DLqr.ScalarMatchesTheClosedForm"});
    c.measure = [] {
      std::vector<Figure> f;
      const ric::RiccatiResult care = ric::SolveCare(M1(1.0), M1(1.0), M1(1.0), M1(1.0));
      const double care_exact = 1.0 + std::sqrt(2.0);
      f.push_back({"scalar CARE a = b = q = r = 1: X", care.ok() ? Sig((*care.solution)(0, 0), 16) : "not solved",
                   "1 + sqrt(2) = " + Sig(care_exact, 16),
                   care.ok() ? Sig(std::abs((*care.solution)(0, 0) - care_exact) / care_exact, 2) + " relative" : ""});
      const ric::RiccatiResult dare = ric::SolveDare(M1(2.0), M1(1.0), M1(1.0), M1(1.0));
      const double dare_exact = 2.0 + std::sqrt(5.0);
      f.push_back({"scalar DARE a = 2, b = q = r = 1: X", dare.ok() ? Sig((*dare.solution)(0, 0), 16) : "not solved",
                   "2 + sqrt(5) = " + Sig(dare_exact, 16),
                   dare.ok() ? Sig(std::abs((*dare.solution)(0, 0) - dare_exact) / dare_exact, 2) + " relative" : ""});
      MatrixXd a(2, 2), b(2, 1), exact(2, 2);
      a << 0, 1, 0, 0;
      b << 0, 1;
      exact << std::sqrt(3.0), 1, 1, std::sqrt(3.0);
      const ric::LqrResult lqr = ric::Lqr(a, b, MatrixXd::Identity(2, 2), M1(1.0));
      if (lqr.gain) {
        f.push_back({"double integrator LQR: K", Sig((*lqr.gain)(0, 0), 16) + ", " + Sig((*lqr.gain)(0, 1), 16),
                     "1, sqrt(3) = " + Sig(std::sqrt(3.0), 16),
                     Sig(std::abs((*lqr.gain)(0, 1) - std::sqrt(3.0)) / std::sqrt(3.0), 2) + " relative (second entry)"});
        f.push_back({"double integrator LQR: ||X - X_exact|| / ||X_exact||",
                     Sig((*lqr.solution - exact).norm() / exact.norm(), 2), "0", "rounding level"});
      } else {
        f.push_back({"double integrator LQR", "not solved", "", lqr.riccati.message});
      }
      return f;
    };
    cases.push_back(c);
  }
  {
    Case c;
    c.id = "riccati.carex";
    c.title = "CARE on the whole CAREX collection";
    c.reference = kCarexNote;
    c.status = Status::kValidatedWithCaveat;
    c.summary =
        "All 21 CAREX examples are generated from their definitions (the six that read data use the "
        "project's own data files), at the default parameters, at the extreme parameters the note "
        "discusses, and the scalable ones at several sizes, and each is solved on four routes "
        "(automatic, Hamiltonian Schur, extended pencil QZ, structure-preserving doubling; the doubling "
        "refuses the examples outside its domain or beyond its accuracy, and the automatic route then "
        "falls back to the direct ones). Each solution is checked for its normalized "
        "residual (gate 1e-13), its closed-loop stability and, where the note gives one, its error against "
        "the closed form; examples without a stabilising solution (2.5: Hamiltonian eigenvalues on the "
        "axis) or whose solution is below double precision (2.8 at epsilon = 1e-8, closed-loop margin "
        "5e-17; 4.1 at n >= 30, condition beyond 1/eps) must be refused with the status that names the "
        "reason. Caveat: CAREX 2.2 (R = [1+e 1; 1 1], cond(R) = 4e8 at e = 1e-8) reaches 2e-13, not 1e-13: "
        "moving X by half a unit in its last place already changes the residual by about 6e-13 "
        "(measured by a test), so no double-precision X can meet 1e-13 and the gate there is 1e-12 "
        "(1e-10 at e = 1e-12). The residual of such equations is evaluated in long double; a double "
        "evaluation reports 6e-10 for the same X.";
    c.tests = Concat(ric::ValidationTestNames(ric::Collection::kCarex),
                     {"CarexValidationRoutes.HamiltonianSchurAndPencilQzAgreeWithinTheirForwardErrors",
                      "CarexValidationRoutes.DoublingAndHamiltonianSchurAgreeWithinTheirForwardErrors",
                      "CarexValidation.Example22ResidualIsAtTheFloorOfDoublePrecision",
                      "CarexValidation.Example28MarginIsHalfEpsilonSquared",
                      "CarexValidation.Example41ConditionGrowsGeometricallyWithTheChainLength",
                      "CarexDefinition.ExamplesHaveTheDimensionsOfBb01ad",
                      "CarexDefinition.ClosedFormSolutionsSatisfyTheirEquations",
                      "RiccatiDataFile.EveryFileParsesAndCarriesTheSlicotLicenceAndSource"});
    c.measure = [] {
      return CollectionFigures(Summarise(ric::CarexValidationSet()),
                               {"CAREX 2.1 (epsilon = 1e-06, default)", "CAREX 2.2 (epsilon = 1e-08, default)",
                                "CAREX 2.6 (epsilon = 1e+07, default)", "CAREX 4.4 (l = 211, n = 421, default)"});
    };
    cases.push_back(c);
  }
  {
    Case c;
    c.id = "riccati.darex";
    c.title = "DARE on the whole DAREX collection";
    c.reference = kDarexNote;
    c.status = Status::kValidated;
    c.summary =
        "All 19 DAREX examples are generated from their definitions (seven read the project's own data "
        "files), at default and extreme parameters and several sizes, and solved on four routes "
        "(automatic, Cayley-transformed Hamiltonian Schur, extended pencil QZ, structure-preserving "
        "doubling), with the same checks as CAREX. The doubling also resolves DAREX 2.5 at tau = 1e10, "
        "which the direct routes refuse: its closed-loop margin matches sqrt(5)/tau. DAREX 1.4: the closed-form X printed with BB02AD has X(3,3) = 0, which leaves a residual "
        "entry of -9.9 (a test computes it); the corrected X(3,3) = -9.9 satisfies the equation exactly "
        "and is the reference here.";
    c.tests = Concat(ric::ValidationTestNames(ric::Collection::kDarex),
                     {"DarexValidationRoutes.CayleySchurAndPencilQzAgreeWithinTheirForwardErrors",
                      "DarexValidationRoutes.DoublingAndPencilQzAgreeWithinTheirForwardErrors",
                      "DarexValidation.Example14IsSolvedWithTheCorrectedEntry",
                      "DarexValidation.Example25MarginIsSqrtFiveOverTau",
                      "DarexDefinition.ExamplesHaveTheDimensionsOfBb02ad",
                      "DarexDefinition.ClosedFormSolutionsSatisfyTheirEquations",
                      "DarexDefinition.Example14SlicotSolutionLeavesAResidualOfMinusNinePointNine"});
    c.measure = [] {
      return CollectionFigures(Summarise(ric::DarexValidationSet()), {"DAREX 2.3 (epsilon = 1e+06, default)"});
    };
    cases.push_back(c);
  }
  {
    Case c;
    c.id = "riccati.diagnosis";
    c.title = "Riccati equations without a stabilising solution are refused with the reason";
    c.reference = "Closed forms: an uncontrollable unstable mode, an unobservable mode on the axis or "
                  "unit circle, Hamiltonian eigenvalues on the axis, singular or indefinite R";
    c.status = Status::kValidated;
    c.summary =
        "Each failure the mathematics allows has its own status and message, and no X is returned: "
        "(A, B) not stabilisable, (Q, A) not detectable, eigenvalues on the stability boundary, R "
        "singular or indefinite, E singular, and a candidate that fails verification (kept only as "
        "diagnostics, never as the answer).";
    c.tests = {"Care.UncontrollableUnstableModeIsReportedAsNotStabilisable",
               "Care.UnobservableModeOnTheAxisIsReportedAsNotDetectable",
               "Care.HamiltonianEigenvaluesOnTheImaginaryAxisAreReported",
               "Care.SingularAndIndefiniteRAreReported",
               "Care.SingularDescriptorIsReported",
               "Care.UnverifiedCandidateIsKeptButNotReturnedAsAnAnswer",
               "Dare.UncontrollableUnstableModeIsReportedAsNotStabilisable",
               "Dare.UnobservableModesOnTheUnitCircleAreReportedAsNotDetectable",
               "Dare.SymplecticEigenvaluesOnTheUnitCircleAreReported",
               "Dare.SingularRPlusBXBAtTheSolutionIsNotAnAnswer",
               "Lqr.FailureLeavesTheGainEmptyAndKeepsTheEvidence"};
    c.measure = [] {
      std::vector<Figure> f;
      MatrixXd a(2, 2), b(2, 1);
      a << 1, 0, 0, -1;
      b << 0, 1;
      const ric::RiccatiResult r = ric::SolveCare(a, b, MatrixXd::Identity(2, 2), M1(1.0));
      f.push_back({"CARE with an uncontrollable mode at s = +1", ric::ToString(r.status),
                   ric::ToString(ric::RiccatiStatus::kNotStabilisable), r.solution ? "X RETURNED" : "no X returned"});
      const ric::RiccatiResult d = ric::SolveDare(MatrixXd::Identity(2, 2) * 1.5, b, MatrixXd::Identity(2, 2), M1(1.0));
      f.push_back({"DARE with an uncontrollable mode at z = 1.5", ric::ToString(d.status),
                   ric::ToString(ric::RiccatiStatus::kNotStabilisable), d.solution ? "X RETURNED" : "no X returned"});
      return f;
    };
    cases.push_back(c);
  }
  {
    Case c;
    c.id = "riccati.optimisation_route";
    c.title = "The stabilising solution as the maximal solution, through Ipopt";
    c.reference = "J. C. Willems, \"Least squares stationary optimal control and the algebraic Riccati "
                  "equation\", IEEE TAC 16(6), 1971: the stabilising solution is the maximal symmetric "
                  "solution of Ric(X) >= 0";
    c.status = Status::kValidatedWithCaveat;
    c.summary =
        "An independent route: maximise trace(X) subject to Ric(X) = L L' (L lower triangular), solved "
        "by the generic Ipopt adaptor, on every CAREX and DAREX example with n <= 4 at its default "
        "parameters and R positive definite. Where Ipopt converges, its X agrees with the direct solver "
        "within 10 x condition x (sum of the two normalized residuals). Caveat: the generic adaptor uses "
        "finite-difference Jacobians and a Lagrangian Hessian by second differences (exact up to rounding "
        "here: the program is quadratic) from the start X = 0, and on the badly scaled examples "
        "(parameters from 1e-6 to 1e8, where entries of X reach 1e12: CAREX 2.1 has X(1,1) of order "
        "2/epsilon^2) and on DAREX 1.5-1.7 it stalls or stops at its iteration limit; it says so and "
        "returns no X. Loosening Ipopt's tolerance or scaling the equations by ||Q|| did not change that, "
        "and the second-difference Hessian that replaced the limited-memory one cut the iterations on "
        "the well-scaled examples (CAREX 1.3: 129 to 18) without rescuing the badly scaled ones (tried); "
        "the outcome on the borderline CAREX 2.4 (epsilon = 1e-6) depends on the rounding of the KKT "
        "factorization (it converges with Ipopt's MUMPS, 6 of 19, and stalls with the dense LDL', 5 of "
        "19). A scaled start would be the next step. The direct solver remains the answer.";
    c.tests = {"RiccatiByOptimisation.CoversTheSmallExamplesOfBothCollections",
               "RiccatiByOptimisation.WhereIpoptConvergesItAgreesWithTheDirectSolver",
               "RiccatiByOptimisation.TheWellScaledExamplesConvergeAndTheOthersSaySoWhenTheyDoNot",
               "RiccatiByIpopt.ScalarCareHasTheClosedFormStabilisingRoot",
               "RiccatiByIpopt.DoubleIntegratorLqrMatchesItsClosedForm",
               "RiccatiByIpopt.ScalarDareHasTheClosedFormStabilisingRoot"};
    c.measure = [] {
      std::vector<Figure> f;
      int converged = 0, total = 0;
      std::string failed;
      for (const RiccatiRouteComparison& r : CompareRiccatiRoutesOnSmallExamples()) {
        ++total;
        if (r.ipopt_status != SolveStatus::kConverged) {
          failed += (failed.empty() ? "" : ", ") + r.label.substr(0, r.label.find(" (")) + " (" + ToString(r.ipopt_status) + ")";
          continue;
        }
        ++converged;
        f.push_back({r.label + ": ||X_ipopt - X_direct|| / ||X_direct||", Sig(r.relative_difference, 2),
                     "<= " + Sig(r.agreement_bound, 2),
                     std::to_string(r.ipopt_iterations) + " Ipopt iterations" +
                         (r.relative_difference <= r.agreement_bound ? "" : "; OUTSIDE the bound")});
      }
      f.insert(f.begin(), Figure{"examples where Ipopt converged", std::to_string(converged) + " of " + std::to_string(total),
                                 "", failed.empty() ? "" : "not converged, reported as such: " + failed});
      return f;
    };
    cases.push_back(c);
  }
  {
    Case c;
    c.id = "riccati.determinism";
    c.title = "Riccati solutions are bit-identical from run to run";
    c.reference = "House rule 7 (same binary and input, same bits)";
    c.status = Status::kValidated;
    c.summary =
        "Repeated solves of the same equation give the same bits, including after solves of other sizes "
        "(LAPACK's blocked kernels are called on buffers of fixed alignment, since the ATLAS build here "
        "otherwise rounds differently depending on where the data sits).";
    c.tests = {"RiccatiDeterminism.RepeatedSolvesAreBitIdentical"};
    c.measure = [] {
      const ric::BenchmarkExample e = ric::MakeCarex(4, 2);
      const ric::RiccatiResult a = ric::SolveCare(e.A, e.B, e.Q, e.R);
      const ric::RiccatiResult b = ric::SolveCare(e.A, e.B, e.Q, e.R);
      const bool same = a.solution && b.solution &&
                        std::memcmp(a.solution->data(), b.solution->data(), sizeof(double) * a.solution->size()) == 0;
      return std::vector<Figure>{{"CAREX 4.2 (n = 100) solved twice", same ? "bit-identical" : "DIFFERENT", "bit-identical", ""}};
    };
    cases.push_back(c);
  }
  return cases;
}

}  // namespace galata::validation

#include <algorithm>

#include "areas.hpp"
#include "format.hpp"
#include "galata/core/units.hpp"
#include "galata/validation/measurements.hpp"

namespace galata::validation {

namespace {

constexpr const char* kCr2144 =
    "Heffley & Jewell, Aircraft Handling Qualities Data, NASA CR-2144 (1972), NT-33A flight condition 1";

std::vector<Figure> Figures(const std::vector<Comparison>& comparisons) {
  std::vector<Figure> f;
  for (const auto& c : comparisons)
    f.push_back({c.symbol + " (" + c.units + ")", Sig(c.computed, 6), Sig(c.published, 6) + " (" + c.table + ")",
                 Percent(c.relative_error, 2) + (c.passes() ? " <= " : " > ") + Percent(c.gate, 2)});
  return f;
}

std::string Worst(const std::vector<Comparison>& comparisons) {
  const auto it = std::max_element(comparisons.begin(), comparisons.end(),
                                   [](const Comparison& a, const Comparison& b) { return a.relative_error < b.relative_error; });
  return it->symbol + " at " + Percent(it->relative_error, 2);
}

std::vector<Figure> BandFigures(const std::vector<BandComparison>& comparisons) {
  std::vector<Figure> f;
  for (const auto& c : comparisons)
    f.push_back({c.symbol, Sig(c.computed, 5), Sig(c.published, 4) + " (" + c.table + ")",
                 "|d| " + Sig(c.deviation(), 2) + (c.within() ? " <= " : " > ") + "band " + Sig(c.band(), 2) +
                     " (inputs " + Sig(c.input_band, 2) + " + print " + Sig(c.published_rounding, 2) + ")"});
  return f;
}

}  // namespace

std::vector<Case> TrimCases() {
  std::vector<Case> cases;
  {
    Case c;
    c.id = "nt33a.trim";
    c.title = "NT-33A trim of the nonlinear model against the published flight condition";
    c.reference = std::string(kCr2144) + ", Tables II-1 and II-2, pp. 21-22";
    c.status = Status::kValidatedWithCaveat;
    c.summary =
        "The model is built from the report's NON-dimensional derivatives and geometry; Ceres trims it to a "
        "residual at machine precision and the trim satisfies the closed-form balance of level flight with "
        "thrust along body x (L = W - D tan(alpha), T = D / cos(alpha)). Mach rounds to the printed 0.204. The "
        "printed dynamic pressure, 61.7 psf, is 0.13% below 1/2 rho V^2 at the report's own 228 ft/s and "
        "sea-level density (the caveat: the gate is 0.2%, not the printed half-unit). The trimmed alpha sits "
        "below the printed 2.2 deg, and the whole difference is accounted for exactly by the linear lift model: "
        "the drag-inclination term -C_D tan(alpha) / C_L_alpha that the conventional C_L = W/(qS) neglects, "
        "plus the small weight-coefficient and elevator-lift terms.";
    c.tests = {"Nt33aChain.TrimResidualIsAtMachinePrecision", "Nt33aChain.TrimSatisfiesTheClosedFormForceBalance",
               "Nt33aChain.DynamicPressureAndMachMatchThePublishedFlightCondition",
               "Nt33aChain.TrimAlphaDiffersFromThePublishedValueByTheDragInclinationTerm"};
    c.measure = [] {
      const auto& r = Nt33aChain();
      std::vector<Figure> f = Figures(Nt33aTrimComparisons());
      f.push_back({"trim residual max |r|", Sig(r.trim.solve.residual, 2), "tolerance 1e-12",
                   r.trim.solve.solver + ", " + std::to_string(r.trim.solve.iterations) + " iterations"});
      f.push_back({"alpha (deg)", Sig(r.alpha_deg, 6), "2.20 (Table II-2)",
                   "difference " + Sig(r.alpha_deg - 2.2, 3) + " deg"});
      f.push_back({"drag-inclination term (deg)", Sig(units::RadiansToDegrees(r.drag_inclination_rad), 4), "", ""});
      f.push_back({"weight-coefficient and elevator terms (deg)",
                   Sig(units::RadiansToDegrees(r.weight_term_rad), 3) + " and " +
                       Sig(units::RadiansToDegrees(r.elevator_term_rad), 3),
                   "", "sum of the three = the alpha shift to " +
                           Sig(std::abs(r.drag_inclination_rad + r.weight_term_rad + r.elevator_term_rad - r.alpha_shift_rad), 2) + " rad"});
      f.push_back({"force balance |L - (W - D tan a)| / W", Sig(r.force_balance_lift_error, 2), "0", "gate 1e-12"});
      return f;
    };
    cases.push_back(c);
  }
  {
    Case c;
    c.id = "nt33a.lateral_derivatives";
    c.title = "NT-33A lateral-directional dimensional derivatives from the linearisation";
    c.reference = std::string(kCr2144) + ", Table II-7, p. 27";
    c.status = Status::kValidated;
    c.summary =
        "Twelve numbers the report computed from the same non-dimensional set by its own route, reproduced from "
        "galata's trim + autodiff linearisation, each within 0.5% (the source prints three figures). They are "
        "body-axis primed derivatives, while the non-dimensional inputs are stability-axis: the model DECLARES "
        "its lateral axes, and stability axes are fixed to the body at the reference alpha. Reading the same "
        "derivatives as body-axis moves C_n_beta by about 10%; rotating them with the instantaneous rather than "
        "the reference alpha moves N'_delta_a by 7%, L'_delta_r by 22%.";
    c.tests = {"Nt33aChain.LateralDerivativesMatchTableII7", "ModelFile.RefusesUndeclaredOrInvalidLateralAxes",
               "AircraftModel.DeclaredAxesChangeTheBodyYawingMomentByAboutTenPercent"};
    c.measure = [] { return Figures(Nt33aLateralDerivatives()); };
    cases.push_back(c);
  }
  {
    Case c;
    c.id = "nt33a.longitudinal_derivatives";
    c.title = "NT-33A longitudinal dimensional derivatives from the linearisation";
    c.reference = std::string(kCr2144) + ", Table II-3, p. 23";
    c.status = Status::kValidated;
    c.summary =
        "Eleven body-axis derivatives, each within 0.5%. They are evaluated at the report's own state "
        "(alpha = 2.2 deg, V = 228 ft/s), with the alpha-dot contribution kept apart as M_w_dot as the table "
        "does; at galata's trim, 0.05 deg lower in alpha, the sin(alpha)-sensitive X_delta_e and X_w would "
        "differ by 2.3% and 1.9% for that reason alone. The printed zeros Z_w_dot and Z_q are exact zeros of "
        "the model (C_L_alpha_dot = C_L_q = 0).";
    c.tests = {"Nt33aChain.LongitudinalDerivativesMatchTableII3"};
    c.measure = [] { return Figures(Nt33aLongitudinalDerivatives()); };
    cases.push_back(c);
  }
  {
    Case c;
    c.id = "nt33a.chain_modes";
    c.title = "NT-33A: all five classical modes from trim and linearisation";
    c.reference = std::string(kCr2144) + ", Tables II-4, II-8 and II-10, pp. 24-30";
    c.status = Status::kValidated;
    c.summary =
        "The end-to-end case: from non-dimensional derivatives to modes with no matrix in the input. Every "
        "modal quantity within 1.5%; the modes are labelled by participation factors alone.";
    c.tests = {"Nt33aChain.AllFiveModesMatchTablesII4AndII8", "Nt33aChain.ModesAreIdentifiedByParticipation"};
    c.measure = [] {
      auto f = Figures(Nt33aChainModes());
      f.push_back({"worst", Worst(Nt33aChainModes()), "", "gate 1.5%"});
      return f;
    };
    cases.push_back(c);
  }
  {
    Case c;
    c.id = "nt33a.hand_assembled_modes";
    c.title = "NT-33A modes from state matrices assembled by hand from the report's dimensional derivatives";
    c.reference = std::string(kCr2144) + ", Appendix C; Tables II-3, II-4, II-7, II-8, II-10";
    c.status = Status::kValidated;
    c.summary =
        "An independent literal reading of Appendix C: the state matrices are assembled from the PRINTED "
        "dimensional derivatives. The tolerance is measured from the source: each input is moved by half a "
        "unit in its own last printed digit (in the unit it is printed in), the changes of each modal quantity "
        "are accumulated, and the published value's own half-unit is added. Every quantity lies in its band "
        "except the phugoid damping ratio (next case).";
    c.tests = {"Nt33aHandAssembled.LateralModesLieWithinTheSourcesOwnRounding",
               "Nt33aHandAssembled.LongitudinalModesOtherThanPhugoidDampingLieWithinTheSourcesOwnRounding"};
    c.measure = [] {
      auto all = Nt33aHandAssembledModes(false);
      std::erase_if(all, [](const BandComparison& b) { return b.symbol == "phugoid_damping_ratio"; });
      return BandFigures(all);
    };
    cases.push_back(c);
  }
  {
    Case c;
    c.id = "nt33a.hand_phugoid_damping";
    c.title = "NT-33A hand-assembled phugoid damping ratio";
    c.reference = std::string(kCr2144) + ", Appendix C and Table II-4, p. 24";
    c.status = Status::kKnownDiscrepancy;
    c.summary =
        "The hand-assembled phugoid damping ratio is about 2% below the published 0.0948, outside the band of "
        "the inputs' own rounding, while the trim-and-linearise chain reproduces it to 0.05%. The cause is one "
        "matrix entry: closing Appendix C's descriptor form by substituting the WHOLE w_dot equation into "
        "M_w_dot w_dot puts M_w_dot (-g sin theta0) / (1 - Z_w_dot) into A(q, theta). M_w_dot multiplies the "
        "rate of change of aerodynamic incidence, and gravity, acting at the c.g., changes w_dot without "
        "changing the flow: in the nonlinear model d(alpha_dot)/d(theta) vanishes in level flight and that "
        "entry is exactly zero. Removing that single entry brings the hand-assembled damping inside the band. "
        "The hand assembly is kept literal (it is worth something only as an independent reading of the "
        "report) and a labelled regression lock holds the gap at its measured size.";
    c.tests = {"Nt33aHandAssembled.PhugoidDampingDiscrepancyRegressionLock",
               "Nt33aHandAssembled.RemovingTheWdotGravityCouplingRecoversThePublishedDamping",
               "Nt33aChain.AllFiveModesMatchTablesII4AndII8"};
    c.measure = [] {
      std::vector<Figure> f;
      for (bool drop : {false, true}) {
        for (const auto& b : Nt33aHandAssembledModes(drop)) {
          if (b.symbol != "phugoid_damping_ratio") continue;
          f.push_back({drop ? "without the M_w_dot (-g sin theta0) entry" : "literal hand assembly", Sig(b.computed, 5),
                       Sig(b.published, 4), Percent((b.computed - b.published) / b.published, 3) + ", band " + Sig(b.band(), 2) +
                                                (b.within() ? " (inside)" : " (outside)")});
        }
      }
      const Eigen::Matrix4d a = Nt33aHandAssembledLongitudinal(false);
      f.push_back({"A(q, theta) of the literal assembly", Sig(a(2, 3), 4) + " 1/s^2", "0 in the nonlinear model", ""});
      return f;
    };
    cases.push_back(c);
  }
  cases.push_back(Case{
      "modes.classification", "Modal classification by participation, not frequency",
      "Participation factors (Perez-Arriaga, Verghese & Schweppe, IEEE TPAS 101(9), 1982); labels as identified in NASA CR-2144",
      Status::kValidated,
      "Modes are labelled by the states that take part in them: phugoid (u, theta), short period (w, q), "
      "Dutch roll (v, r), roll subsidence (p), spiral (phi), assigned jointly to maximise the total score. A "
      "unit test builds a system whose phugoid block is deliberately faster than its short-period block; a "
      "frequency rule would swap them. Left eigenvectors are null vectors of (A - lambda I)^T, never an "
      "inverted eigenvector matrix.",
      {"Modes.ClassifiesLongitudinalModesByParticipationNotByFrequency", "Modes.ConventionalOrderingIsLabelledTheSameWay",
       "Modes.ParticipationIsInvariantUnderStateScaling", "Nt33aChain.ModesAreIdentifiedByParticipation"},
      {}});
  cases.push_back(Case{
      "trim.solvers", "Trim by Newton, Ceres and Ipopt: one catalogue, every solver",
      "Closed-form conditions of steady flight (zero state derivatives; centripetal balance in a steady turn)",
      Status::kValidated,
      "Thirteen cases (level, climb, descent, faster, 3000 m, turns by bank and by rate, ball-centred and "
      "climbing turns, a 2 g pull-up, a minimum-effort over-actuated trim, the steepest climb at the thrust "
      "limit, and a speed beyond the thrust limit) run through every solver. Each supported case trims with "
      "every acceleration of the 12-state model below the tolerance, Ceres and Ipopt agree with the Newton "
      "reference, unsupported cases are refused with a reason, and the unreachable case is reported as not "
      "trimmed by all three, including when Ceres reports CONVERGENCE.",
      {"AllSolvers/TrimCatalogueTest.TrimsOrSaysWhyNot/newton_turn_bank_30deg",
       "AllSolvers/TrimCatalogueTest.TrimsOrSaysWhyNot/ceres_pull_up_2g",
       "AllSolvers/TrimCatalogueTest.TrimsOrSaysWhyNot/ipopt_maximum_climb_at_thrust_limit",
       "AllSolvers/TrimCatalogueTest.TrimsOrSaysWhyNot/ceres_beyond_thrust_limit",
       "CeresAndIpopt/TrimAgreementTest.AgreesWithTheNewtonReference/ipopt_climbing_turn",
       "TrimSolvers.SteadyTurnSatisfiesTheCentripetalBalanceInNed", "TrimSolvers.MaximumClimbSitsOnTheThrustLimit",
       "TrimSolvers.MinimumEffortTrimNeedsNoMoreEffortThanTheCoordinatedTrim",
       "TrimSolvers.CeresConvergenceWithAResidualAboveToleranceIsNotATrim", "StatusMapping.CeresTable",
       "StatusMapping.IpoptTable", "StatusMapping.NewtonTable"},
      {}});
  cases.push_back(Case{
      "linearize.cross_check", "Linearisation two ways: autodiff against Richardson central differences",
      "Each method against the other, within the finite-difference error estimate", Status::kSelfConsistent,
      "Forward-mode dual numbers through the same templated functor against central differences with a per-entry "
      "truncation-plus-rounding estimate, at the trim and at awkward points (alpha ~ 0, beta = 0, tiny rates, "
      "a banked state with sideslip): every entry of A and B agrees within the estimate. At a symmetric trim "
      "the longitudinal and lateral axes decouple exactly; in a turn they do not.",
      {"Linearize.AutodiffAndFiniteDifferencesAgreeWithinTheEstimateAtTrim", "Linearize.AgreeAtAwkwardPoints",
       "Linearize.TheAxesDecoupleAtASymmetricTrim", "Linearize.TheAxesCoupleInATurn"},
      {}});
  return cases;
}

}  // namespace galata::validation

#pragma once
// Measurements behind the validation cases. The validation tests assert on these and the
// report prints them, so a figure in docs/VERIFICATION.md is exactly what a test checked.
#include <string>
#include <vector>

#include "galata/core/modal.hpp"
#include "galata/core/state_space.hpp"
#include "galata/problems/flight_dynamics.hpp"
#include "galata/analyses/trim.hpp"

namespace galata::validation {

// ---- U.S. Standard Atmosphere 1976, Table I
struct AtmosphereCell {
  double altitude_m = 0.0;
  std::string quantity;   // temperature, pressure, density, speed_of_sound, molecular_scale_temperature
  std::string printed;    // as printed, in the table's unit
  double published = 0.0, computed = 0.0;  // in the table's unit
  double units_in_last_place = 0.0;         // |computed - published| / (unit of the last printed digit)
  bool rounds_to_printed = false;           // units_in_last_place <= 0.5
};
std::vector<AtmosphereCell> CompareAtmosphereWithTable1();

struct LayerTop {
  int layer = 0;
  double top_geopotential_m = 0.0;
  double recurrence_pressure_Pa = 0.0;  // eq. (33a)/(33b) chained from sea level
  double integrated_pressure_Pa = 0.0;  // hydrostatic equation integrated by Dormand-Prince
  double relative_difference = 0.0;
  double base_temperature_K = 0.0;      // derived by the recurrence
  double closed_form_base_temperature_K = 0.0;  // 288.15 + sum of L_b dH_b, exact decimals
};
std::vector<LayerTop> CheckAtmosphereLayers();

// ---- Rigid body, closed forms of Euler's equations
struct ConvergenceStudy {
  std::vector<double> steps_s, errors;
  double observed_order = 0.0;  // log2 of the last error ratio
};
ConvergenceStudy SymmetricTopPrecession(bool oblate);
struct IntermediateAxisResult {
  double max_relative_error_e1 = 0.0, max_relative_error_e3 = 0.0;  // against cosh/sinh, pointwise
  double growth_e_foldings = 0.0;
  double major_axis_max_growth = 0.0, minor_axis_max_growth = 0.0;  // max |perturbation| / initial
};
IntermediateAxisResult IntermediateAxisInstability();
struct ConservationResult {
  double energy_relative_drift = 0.0;
  double momentum_ned_relative_drift = 0.0;  // |L_ned(t) - L_ned(0)| / |L_ned(0)|, worst over the run
  double momentum_body_magnitude_drift = 0.0;
  long steps = 0;
};
ConservationResult TorqueFreeConservation();

// ---- NT-33A, NASA CR-2144
struct Published {
  std::string symbol, printed, units, table;
  double value = 0.0, half_unit = 0.0;
};
Published Nt33aPublished(const std::string& symbol);

struct Comparison {
  std::string symbol, table, units;
  double computed = 0.0, published = 0.0;
  double relative_error = 0.0;  // |computed - published| / |published|
  double gate = 0.0;            // relative
  bool passes() const { return relative_error <= gate; }
};

struct Nt33aChainResult {
  AircraftModel model;
  TrimResult trim;
  Linearization linearization;  // autodiff, at the trim
  StateSpace longitudinal, lateral;
  std::vector<Mode> longitudinal_modes, lateral_modes;
  double dynamic_pressure_psf = 0.0, mach = 0.0, alpha_deg = 0.0, lift_coefficient = 0.0;
  // Decomposition of alpha_trim - alpha_reference for the linear lift model in level flight:
  // [W/(qS) - CL_ref - CL_de de - CD tan(alpha)] / CL_alpha.
  double alpha_shift_rad = 0.0, drag_inclination_rad = 0.0, weight_term_rad = 0.0, elevator_term_rad = 0.0;
  double force_balance_lift_error = 0.0;  // |L - (W - D tan a)| / W
  double force_balance_thrust_error = 0.0;  // |T - D / cos a| / D
};
const Nt33aChainResult& Nt33aChain();  // computed once, with the Ceres solver

std::vector<Comparison> Nt33aTrimComparisons();           // Table II-2
std::vector<Comparison> Nt33aLateralDerivatives();        // Table II-7, at the trim
std::vector<Comparison> Nt33aLongitudinalDerivatives();   // Table II-3, at the report's point
std::vector<Comparison> Nt33aChainModes();                // Tables II-4, II-8, II-10

// The hand-assembled route: state matrices assembled from the report's own dimensional
// derivatives (Appendix C), the tolerance measured from the source's rounding.
struct BandComparison {
  std::string symbol, table;
  double computed = 0.0, published = 0.0;
  double input_band = 0.0;      // accumulated |change| from half-unit perturbations of each input
  double published_rounding = 0.0;
  double band() const { return input_band + published_rounding; }
  double deviation() const;     // |computed - published|
  bool within() const { return deviation() <= band(); }
};
// `drop_wdot_gravity_coupling` removes the M_wdot (-g sin theta0) term that closing Appendix
// C's descriptor form with the whole w_dot equation puts into A(q, theta).
std::vector<BandComparison> Nt33aHandAssembledModes(bool drop_wdot_gravity_coupling = false);
Eigen::Matrix4d Nt33aHandAssembledLongitudinal(bool drop_wdot_gravity_coupling = false);
Eigen::Matrix4d Nt33aHandAssembledLateral();

}  // namespace galata::validation

// Trim the NT-33A with each solver, linearise it two ways and print its modes: the library's
// main route in forty lines. Usage: nt33a_trim_and_linearise <model.yaml>
#include <cstdio>

#include "galata/analyses/aircraft_modes.hpp"
#include "galata/models/model_file.hpp"
#include "galata/analyses/linearize.hpp"
#include "galata/analyses/trim.hpp"

int main(int argc, char** argv) {
  using namespace galata;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <model.yaml>\n", argv[0]);
    return 2;
  }
  const AircraftModel model = LoadAircraftModel(argv[1]);
  const auto& fc = model.flight_condition;
  const TrimProblem problem = TrimProblem::Make(model, Manoeuvre::kStraight, fc.altitude_m, fc.airspeed_m_s,
                                                fc.flight_path_angle_rad);
  std::optional<TrimPoint> point;
  for (SolverId solver : EquationSolvers()) {
    const TrimResult t = Trim(model, problem, solver);
    std::printf("%-6s %-10s iterations %3d  max|r| %.2e  alpha %.6f rad\n", ToString(solver), ToString(t.solve.status),
                t.solve.iterations, t.solve.residual, t.ok() ? t.point->alpha_rad() : 0.0);
    if (!t.ok()) return 1;
    if (!point) point = t.point;
  }
  const Eigen::VectorXd x = FlightStateAt(*point), u = FlightInputsAt(*point);
  const Linearization fd = Linearize(model, x, u, LinearizationMethod::kCentralDifference);
  const Linearization ad = Linearize(model, x, u, LinearizationMethod::kAutodiff);
  const LinearizationComparison c = CompareLinearizations(fd, ad);
  std::printf("autodiff vs central differences: max |difference| %.2e, %s\n", c.max_abs_difference,
              c.within_estimate ? "within the FD error estimate" : "OUTSIDE the FD error estimate");
  for (const auto& modes : {LongitudinalModes(LongitudinalSubsystem(ad)), LateralModes(LateralSubsystem(ad))})
    for (const Mode& m : modes)
      std::printf("%-16s %+.6f %+.6fj  zeta %.5f  wn %.5f rad/s\n", m.label.c_str(), m.eigenvalue.real(),
                  m.eigenvalue.imag(), m.damping_ratio, m.natural_frequency_rad_s);
  return c.within_estimate ? 0 : 1;
}

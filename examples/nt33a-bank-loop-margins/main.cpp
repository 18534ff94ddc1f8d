// The NT-33A bank-angle loop: aileron to bank angle through a gain of 0.5, negative unit
// feedback. Its classical gain margin is INFINITE (the phase never reaches -180 deg), yet
// the disk margin, which varies gain and phase together, is finite: the loop is less robust
// than its gain margin says. Usage: nt33a_bank_loop_margins <model.yaml> [system-file-out]
// Exits non-zero unless both statements hold.
#include <cmath>
#include <cstdio>

#include "galata/models/model_file.hpp"
#include "galata/robustness/disk_margin.hpp"
#include "galata/robustness/margins.hpp"
#include "galata/analyses/linearize.hpp"
#include "galata/analyses/trim.hpp"

int main(int argc, char** argv) {
  using namespace galata;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s <model.yaml> [system-file-out]\n", argv[0]);
    return 2;
  }
  const AircraftModel model = LoadAircraftModel(argv[1]);
  const auto& fc = model.flight_condition;
  const TrimResult t = Trim(model, TrimProblem::Make(model, Manoeuvre::kStraight, fc.altitude_m, fc.airspeed_m_s, 0.0), SolverId::kCeres);
  if (!t.trimmed()) return 1;
  const Linearization lin = Linearize(model, FlightStateAt(*t.point), FlightInputsAt(*t.point), LinearizationMethod::kAutodiff);
  const StateSpace lateral = LateralSubsystem(lin);  // states [v p r phi], inputs [aileron rudder]
  StateSpace loop;
  loop.A = lateral.A;
  loop.B = 0.5 * lateral.B.col(0);   // the gain of 0.5 on aileron
  loop.C = lateral.C.row(3);         // bank angle
  loop.D = Eigen::MatrixXd::Zero(1, 1);
  loop.states = lateral.states;
  loop.inputs = {"aileron_rad"};
  loop.outputs = {"phi_rad"};
  if (argc > 2) WriteSystemFile(loop, argv[2], "NT-33A bank-angle loop: 0.5 x (phi / aileron), negative unit feedback");

  const robustness::MarginReport m = robustness::StabilityMargins(loop);
  const robustness::DiskMarginResult d = robustness::DiskMargin(loop, 0.0);
  std::printf("closed loop stable: %s\n", m.closed_loop_stable ? "yes" : "no");
  std::printf("phase crossovers: %zu -> gain margin %s\n", m.gain_margins.size(),
              std::isinf(m.gain_margin) ? "infinite" : std::to_string(m.gain_margin).c_str());
  for (const auto& p : m.phase_margins)
    std::printf("phase margin %.4f deg at %.4f rad/s, delay margin %.4f s\n", p.value_deg, p.frequency_rad_s, p.delay_margin_s);
  std::printf("disk margin alpha %.5f: gain may vary within [%.4f, %.4f] and phase by +/- %.3f deg, together, "
              "critical at %.4f rad/s (%s)\n",
              d.alpha, d.gain_min, d.gain_max, d.phase_margin_deg, d.frequency_rad_s, d.norm.is_exact ? "exact" : "bound");
  const bool claim = m.closed_loop_stable && std::isinf(m.gain_margin) && std::isfinite(d.alpha) && d.alpha < 2.0 &&
                     std::isfinite(d.gain_max);
  std::printf("%s\n", claim ? "infinite gain margin, finite disk margin: as claimed" : "CLAIM FAILED");
  return claim ? 0 : 1;
}

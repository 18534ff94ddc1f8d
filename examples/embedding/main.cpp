// A design study's smallest use of galata, through the installed package: trims the NT-33A
// (the model file installed under share/galata/models/nt33a) at its flight condition, and
// prints the trim and the margins of its bank-angle loop (aileron to bank angle through a gain
// of 0.5, negative unit feedback). Usage: embedding <nt33a-fc1.yaml>
#include <cmath>
#include <cstdio>

#include "galata/analyses/flight_condition.hpp"
#include "galata/core/units.hpp"
#include "galata/models/model_file.hpp"

int main(int argc, char** argv) {
  using namespace galata;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <nt33a-fc1.yaml>\n", argv[0]);
    return 2;
  }
  const AircraftModel model = LoadAircraftModel(argv[1]);
  const auto& fc = model.flight_condition;
  PointAnalysisOptions options;
  options.loops = {{{"bank", {"aileron_rad"}, {"phi_rad"}, 0.5, FeedbackSign::kNegative, {}}, PlantAxis::kLateral}};
  const FlightConditionAnalysis point = AnalyseFlightCondition(
      model, TrimProblem::Make(model, Manoeuvre::kStraight, fc.altitude_m, fc.airspeed_m_s, 0.0), options);
  if (!point.ok()) {
    std::fprintf(stderr, "%s\n", point.message.c_str());
    return 1;
  }
  std::printf("trimmed at %.0f m, %.1f m/s: alpha %.4f deg\n", fc.altitude_m, fc.airspeed_m_s,
              units::RadiansToDegrees(point.trim.point->alpha_rad()));

  const LoopAnalysis& bank = point.loops[0];
  const robustness::MarginReport& m = *bank.margins;
  const robustness::DiskMarginResult& d = bank.disk_margins[0];
  std::printf("bank loop closed-loop stable: %s\n", m.closed_loop_stable ? "yes" : "no");
  std::printf("gain margin %s\n", std::isinf(m.gain_margin) ? "infinite" : std::to_string(m.gain_margin).c_str());
  for (const auto& p : m.phase_margins)
    std::printf("phase margin %.4f deg at %.4f rad/s\n", p.value_deg, p.frequency_rad_s);
  std::printf("disk margin alpha %.5f: gain within [%.4f, %.4f], phase +/- %.3f deg\n", d.alpha, d.gain_min,
              d.gain_max, d.phase_margin_deg);
  return m.closed_loop_stable && !m.phase_margins.empty() && std::isfinite(d.alpha) ? 0 : 1;
}

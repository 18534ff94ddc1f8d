// The NT-33A bank-angle loop: aileron to bank angle through a gain of 0.5, negative unit
// feedback. Its classical gain margin is INFINITE (the phase never reaches -180 deg), yet
// the disk margin, which varies gain and phase together, is finite: the loop is less robust
// than its gain margin says. Usage: nt33a_bank_loop_margins <model.yaml> [system-file-out]
// Exits non-zero unless both statements hold.
#include <cmath>
#include <cstdio>

#include <iostream>

#include "galata/analyses/flight_condition.hpp"
#include "galata/models/model_file.hpp"
#include "galata/reporting/text.hpp"

int main(int argc, char** argv) {
  using namespace galata;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s <model.yaml> [system-file-out]\n", argv[0]);
    return 2;
  }
  const AircraftModel model = LoadAircraftModel(argv[1]);
  const auto& fc = model.flight_condition;
  // One point through the pipeline: trim (Ceres), autodiff linearisation, modes, and the loop.
  PointAnalysisOptions options;
  options.loops = {{{"bank", {"aileron_rad"}, {"phi_rad"}, 0.5, FeedbackSign::kNegative, {}}, PlantAxis::kLateral}};
  const FlightConditionAnalysis point = AnalyseFlightCondition(
      model, TrimProblem::Make(model, Manoeuvre::kStraight, fc.altitude_m, fc.airspeed_m_s, 0.0), options);
  if (!point.ok()) {
    std::fprintf(stderr, "%s\n", point.message.c_str());
    return 1;
  }
  const LoopAnalysis& bank = point.loops[0];
  if (argc > 2) WriteSystemFile(bank.loop, argv[2], "NT-33A bank-angle loop: 0.5 x (phi / aileron), negative unit feedback");

  const robustness::MarginReport& m = *bank.margins;
  const robustness::DiskMarginResult& d = bank.disk_margins[0];
  std::cout << "margins of the bank loop:\n";
  reporting::WriteTable(std::cout, m);
  std::cout << "disk margin (gain and phase varied together):\n";
  reporting::PrintKeyValues(std::cout, reporting::TableRows(d));
  std::cout << std::flush;
  const bool claim = m.closed_loop_stable && std::isinf(m.gain_margin) && std::isfinite(d.alpha) && d.alpha < 2.0 &&
                     std::isfinite(d.gain_max);
  std::printf("%s\n", claim ? "infinite gain margin, finite disk margin: as claimed" : "CLAIM FAILED");
  return claim ? 0 : 1;
}

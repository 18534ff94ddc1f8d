// A design question answered with galata's study API, in a program of its own: how far aft may
// the NT-33A's centre of mass move before the bank-angle loop (aileron to bank angle through a
// gain of 0.5) keeps less than a given disk margin? It prints, beside the answer, the two other
// limits the same records show: the neutral point, and where the directional stiffness vanishes. The study is declared in code (no study
// file), swept by RunStudy on every core, and each finished point's record reaches this
// program's callback, with its evidence: status, trim residual, the disk margin's method.
// Usage: design-study <nt33a-fc1.yaml> [threshold alpha, default 0.8]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "galata/models/model_file.hpp"
#include "galata/study/study.hpp"

int main(int argc, char** argv) {
  using namespace galata;
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s <nt33a-fc1.yaml> [threshold disk margin alpha]\n", argv[0]);
    return 2;
  }
  const double threshold = argc == 3 ? std::strtod(argv[2], nullptr) : 0.8;
  if (!(threshold > 0.0 && threshold < 2.0)) {
    std::fprintf(stderr, "the threshold is a disk margin alpha within (0, 2)\n");
    return 2;
  }
  study::Study s;
  s.path = s.model_path = argv[1];
  s.model = LoadAircraftModel(argv[1]);
  s.design = study::SweepDesign::kGrid;
  // From 10% of the chord forward of the derivatives' reference point to 40% aft, in 1% steps.
  s.axes = {{.variable = study::SweepVariable::kCenterOfMass, .derivative = "", .from = -0.10, .to = 0.40, .count = 51}};
  s.samples = 51;
  s.analyses.solver = SolverId::kNewton;
  s.analyses.margins = s.analyses.sensitivity = s.analyses.hinf_norm = false;
  s.analyses.loops = {{{"bank", {"aileron_rad"}, {"phi_rad"}, 0.5, FeedbackSign::kNegative, {}}, PlantAxis::kLateral}};

  struct Point {
    double alpha = NAN;
    bool longitudinally_stable = true;
    std::string status, method;
  };
  std::map<double, Point> by_cm;  // the callback is never called concurrently
  study::RunOptions options;
  options.include_timing = false;
  const study::RunSummary run = study::RunStudy(s, options, [&](const nlohmann::json& r) {
    Point p;
    p.status = r["status"].get<std::string>();
    if (p.status == "analysed") {
      const nlohmann::json& d = r["analysis"]["loops"][0]["disk_margins"][0];
      if (d["status"] == "converged") p.alpha = d["alpha"].get<double>();
      p.method = d["evidence"].value("method", "");
      for (const nlohmann::json& m : r["analysis"]["modes"]["longitudinal"]) p.longitudinally_stable = p.longitudinally_stable && m["stable"].get<bool>();
    }
    by_cm[r["condition"]["center_of_mass_aft_mac"].get<double>()] = p;
  });
  std::printf("swept the centre of mass over %ld points at %.0f m, %.1f m/s (%ld not analysed)\n", run.done,
              s.model.flight_condition.altitude_m, s.model.flight_condition.airspeed_m_s, run.failed);
  // What else limits the centre of mass, for comparison: the first point whose longitudinal
  // modes are not all stable (past the neutral point), and where the directional stiffness about
  // the centre of mass, Cn_beta + (d / b) CY_beta, vanishes (the fin's arm shortened to nothing).
  for (const auto& [cm, p] : by_cm)
    if (p.status == "analysed" && !p.longitudinally_stable) {
      std::printf("longitudinally unstable from %.2f MAC (a longitudinal mode is unstable: past the neutral point)\n", cm);
      break;
    }
  const auto& aero = s.model.aero;
  if (aero.CY_beta < 0.0)
    std::printf("the directional stiffness Cn_beta + (d/b) CY_beta vanishes at %.3f MAC\n",
                -aero.Cn_beta * s.model.geometry.wing_span_m / aero.CY_beta / s.model.geometry.mean_aerodynamic_chord_m);
  // The first point aft of which the margin is below the threshold, and where it crosses,
  // interpolated linearly between the two grid points around it.
  double previous_cm = NAN, previous_alpha = NAN;
  for (const auto& [cm, p] : by_cm) {
    if (!std::isfinite(p.alpha)) {
      std::printf("at %.2f MAC the point is not analysed (%s): the study stops answering there\n", cm, p.status.c_str());
      return 1;
    }
    if (p.alpha < threshold) {
      if (!std::isfinite(previous_alpha)) {
        std::printf("the disk margin alpha is %.4f < %.4f already at %.2f MAC, the study's forward end\n", p.alpha, threshold, cm);
        return 0;
      }
      const double crossing = previous_cm + (cm - previous_cm) * (previous_alpha - threshold) / (previous_alpha - p.alpha);
      std::printf("bank loop disk margin alpha %.4f at %.2f MAC, %.4f at %.2f MAC\n", previous_alpha, previous_cm, p.alpha, cm);
      std::printf("disk margin falls below %.4f at %.4f MAC aft of the reference point\n", threshold, crossing);
      std::printf("method: %s\n", p.method.c_str());
      return 0;
    }
    previous_cm = cm;
    previous_alpha = p.alpha;
  }
  std::printf("the disk margin stays at or above %.4f over the whole range (%.4f at %.2f MAC)\n", threshold, previous_alpha, previous_cm);
  return 0;
}

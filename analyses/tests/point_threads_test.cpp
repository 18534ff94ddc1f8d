// The point pipeline from eight threads at once, 200 times, on one shared model: every result
// bit for bit the serial one's, whichever solver trimmed it.
#include <atomic>
#include <cstring>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "galata/analyses/flight_condition.hpp"
#include "galata/models/model_file.hpp"
#include "galata/testing/matrix_compare.hpp"

namespace galata {
namespace {

void Append(std::vector<double>& f, const Eigen::MatrixXd& m) { f.insert(f.end(), m.data(), m.data() + m.size()); }

// Every number the pipeline computes, except wall times.
std::vector<double> Fingerprint(const FlightConditionAnalysis& r) {
  std::vector<double> f;
  f.push_back(static_cast<double>(r.status));
  f.push_back(r.trim.solve.residual);
  f.push_back(r.trim.solve.iterations);
  if (r.trim.point) f.insert(f.end(), r.trim.point->z.begin(), r.trim.point->z.end());
  if (r.linearization) {
    Append(f, r.linearization->A);
    Append(f, r.linearization->B);
  }
  for (const auto* modes : {&r.longitudinal_modes, &r.lateral_modes})
    for (const Mode& m : *modes) {
      f.push_back(m.eigenvalue.real());
      f.push_back(m.eigenvalue.imag());
      f.push_back(m.label_score);
    }
  for (const LoopAnalysis& a : r.loops) {
    if (a.margins) {
      f.push_back(a.margins->phase_margin_deg);
      f.push_back(a.margins->phase_margin_frequency_rad_s);
      f.push_back(a.margins->delay_margin_s);
      f.push_back(a.margins->gain_margin);
    }
    for (const auto& d : a.disk_margins) {
      f.push_back(d.alpha);
      f.push_back(d.frequency_rad_s);
      f.push_back(d.norm.norm);
    }
    if (a.sensitivity) {
      f.push_back(a.sensitivity->ms);
      f.push_back(a.sensitivity->mt);
      f.push_back(a.sensitivity->ms_frequency_rad_s);
    }
    if (a.hinf_norm) {
      f.push_back(a.hinf_norm->norm);
      f.push_back(a.hinf_norm->frequency_rad_s);
      f.push_back(a.hinf_norm->lower_bound);
    }
  }
  return f;
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

TEST(PointPipelineThreads, EightThreadsTwoHundredTimesGiveTheSerialBits) {
  const AircraftModel model = LoadAircraftModel(galata::testing::SourcePath("models/nt33a/nt33a-fc1.yaml"));
  const auto& fc = model.flight_condition;
  // Three conditions x three solvers, each with a SISO and a MIMO loop.
  std::vector<TrimProblem> conditions = {
      TrimProblem::Make(model, Manoeuvre::kStraight, fc.altitude_m, fc.airspeed_m_s, 0.0),
      TrimProblem::Make(model, Manoeuvre::kTurnByBank, fc.altitude_m, fc.airspeed_m_s, 0.0, 0.3),
      TrimProblem::Make(model, Manoeuvre::kStraight, fc.altitude_m, 1.2 * fc.airspeed_m_s, 0.05)};
  std::vector<PointAnalysisOptions> options;
  for (SolverId solver : EquationSolvers()) {
    PointAnalysisOptions o;
    o.solver = solver;
    o.cross_check = true;
    o.loops = {{{"bank", {"aileron_rad"}, {"phi_rad"}, 0.5, FeedbackSign::kNegative}, PlantAxis::kLateral},
               {{"lateral", {"aileron_rad", "rudder_rad"}, {"phi_rad", "r_rad_s"}, 1.0, FeedbackSign::kNegative},
                PlantAxis::kLateral}};
    options.push_back(o);
  }
  const int cases = static_cast<int>(conditions.size() * options.size());
  std::vector<std::vector<double>> serial(cases);
  for (int c = 0; c < cases; ++c) {
    const FlightConditionAnalysis r = AnalyseFlightCondition(model, conditions[c % conditions.size()], options[c / conditions.size()]);
    ASSERT_TRUE(r.ok()) << options[c / conditions.size()].solver << ": " << r.message;
    serial[c] = Fingerprint(r);
  }

  constexpr int kThreads = 8, kRuns = 200;
  std::atomic<int> next{0}, mismatches{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t)
    pool.emplace_back([&] {
      for (int run = next++; run < kRuns; run = next++) {
        const int c = run % cases;
        const FlightConditionAnalysis r =
            AnalyseFlightCondition(model, conditions[c % conditions.size()], options[c / conditions.size()]);
        if (!SameBits(Fingerprint(r), serial[c])) ++mismatches;
      }
    });
  for (auto& t : pool) t.join();
  EXPECT_EQ(next.load(), kRuns + kThreads);
  EXPECT_EQ(mismatches.load(), 0) << "of " << kRuns << " concurrent runs";
}

}  // namespace
}  // namespace galata

// Two NT-33A lateral loops closed at once: aileron to bank angle (gain 0.5) and rudder to
// sideslip. It prints the principal gains (singular values) of the loop, the MIMO peaks M_S and
// M_T, and shows why per-channel margins are optimistic: each loop broken alone (the others
// closed) tolerates a disk of size alpha_i, but a perturbation in BOTH channels at once of
// size only 1/M_S makes I + L(jw) singular, i.e. destabilises the loop. Exits non-zero unless
// that simultaneous perturbation is smaller than every loop-at-a-time disk and really
// destabilises. Usage: nt33a_lateral_mimo <model.yaml>
#include <cmath>
#include <cstdio>

#include <Eigen/SVD>

#include "galata/analyses/flight_condition.hpp"
#include "galata/models/model_file.hpp"
#include "galata/robustness/disk_margin.hpp"
#include "galata/robustness/frequency_response.hpp"
#include "galata/robustness/singular_values.hpp"

int main(int argc, char** argv) {
  using namespace galata;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <model.yaml>\n", argv[0]);
    return 2;
  }
  const AircraftModel model = LoadAircraftModel(argv[1]);
  const auto& fc = model.flight_condition;
  // One point through the pipeline: trim (Ceres), autodiff linearisation, the 2x2 loop from
  // [aileron rudder] to [bank angle, sideslip] with gains 0.5 and 2, and its M_S and M_T.
  PointAnalysisOptions options;
  LoopSpec lateral{"lateral", {"aileron_rad", "rudder_rad"}, {"phi_rad", "beta_rad"}, 1.0, FeedbackSign::kNegative, {0.5, 2.0}};
  options.loops = {{lateral, PlantAxis::kLateral}};
  const FlightConditionAnalysis point = AnalyseFlightCondition(
      model, TrimProblem::Make(model, Manoeuvre::kStraight, fc.altitude_m, fc.airspeed_m_s, 0.0), options);
  if (!point.ok() || !point.loops[0].sensitivity) {
    std::fprintf(stderr, "%s\n", point.message.c_str());
    return 1;
  }
  const StateSpace& loop = point.loops[0].loop;

  const auto sigma = robustness::SingularValues(loop, {0.01, 0.1, 1.0, 10.0});
  for (std::size_t k = 0; k < sigma.frequency_rad_s.size(); ++k)
    std::printf("principal gains at %6.2f rad/s: %.4g and %.4g (condition %.3g)\n", sigma.frequency_rad_s[k],
                sigma.singular_values[k](0), sigma.singular_values[k](1), sigma.condition_number[k]);
  const robustness::SensitivityReport& s = *point.loops[0].sensitivity;
  std::printf("closed loop stable: %s; M_S %.5f at %.4f rad/s, M_T %.5f at %.4f rad/s; SISO guaranteed margins: %s\n",
              s.closed_loop_stable ? "yes" : "no", s.ms, s.ms_frequency_rad_s, s.mt, s.mt_frequency_rad_s,
              s.guaranteed.available ? "given" : ("refused (" + s.guaranteed.reason + ")").c_str());
  const auto disks = robustness::LoopAtATimeDiskMargins(loop, 1.0);  // skew +1: the 1/M_S disk of each loop
  double smallest_loop_disk = INFINITY;
  for (std::size_t i = 0; i < disks.size(); ++i) {
    std::printf("loop %s alone (other closed): disk margin %.5f at %.4f rad/s\n", loop.inputs[i].c_str(), disks[i].alpha,
                disks[i].frequency_rad_s);
    smallest_loop_disk = std::min(smallest_loop_disk, disks[i].alpha);
  }
  // The simultaneous perturbation: at the M_S frequency, I + L = U Sigma V^H, and
  // Delta = -sigma_min u_min v_min^H makes I + L + Delta singular with ||Delta|| = 1/M_S.
  const Eigen::MatrixXcd l = robustness::FrequencyResponse(loop, {s.ms_frequency_rad_s}).response[0];
  const Eigen::MatrixXcd i_plus_l = Eigen::MatrixXcd::Identity(2, 2) + l;
  Eigen::JacobiSVD<Eigen::MatrixXcd> svd(i_plus_l, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double size = svd.singularValues()(1);
  const Eigen::MatrixXcd delta = -size * svd.matrixU().col(1) * svd.matrixV().col(1).adjoint();
  const double remaining = Eigen::JacobiSVD<Eigen::MatrixXcd>(i_plus_l + delta).singularValues()(1);
  std::printf("a perturbation in both channels at once of size %.5f (= 1/M_S) leaves sigma_min(I + L + Delta) = %.2e: "
              "the loop is destabilised by less than any single-loop disk (smallest %.5f)\n",
              size, remaining, smallest_loop_disk);
  const bool claim = s.closed_loop_stable && std::abs(size - 1.0 / s.ms) < 1e-6 * size && remaining < 1e-12 &&
                     size < smallest_loop_disk && !s.guaranteed.available;
  std::printf("%s\n", claim ? "per-channel margins are optimistic: as claimed" : "CLAIM FAILED");
  return claim ? 0 : 1;
}

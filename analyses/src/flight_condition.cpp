#include "galata/analyses/flight_condition.hpp"

#include <cmath>
#include <stdexcept>

#include "galata/core/dual.hpp"

namespace galata {

const char* ToString(PlantAxis axis) {
  switch (axis) {
    case PlantAxis::kLongitudinal: return "longitudinal";
    case PlantAxis::kLateral: return "lateral";
    case PlantAxis::kFull: return "full";
  }
  return "unknown";
}

PlantAxis ParsePlantAxis(const std::string& text) {
  if (text == "longitudinal") return PlantAxis::kLongitudinal;
  if (text == "lateral") return PlantAxis::kLateral;
  if (text == "full") return PlantAxis::kFull;
  throw std::invalid_argument("unknown axis '" + text + "'; choose one of: longitudinal, lateral, full");
}

namespace {

// d alpha / d(u, w) and d beta / d(u, v, w) at the trim's body velocity, by differentiating the
// model's own air-data definition with dual numbers.
struct AirDataRows {
  double alpha_u, alpha_w, beta_u, beta_v, beta_w;
};
AirDataRows AirDataDerivatives(const Linearization& lin) {
  using D = Dual<3>;
  if (!(std::hypot(lin.x0(0), lin.x0(2)) > 0.0))
    throw std::invalid_argument("LoopPlant: alpha and beta are undefined at zero airspeed in the x-z plane");
  const Vector3<D> v_body(D(lin.x0(0), 0), D(lin.x0(1), 1), D(lin.x0(2), 2));
  const AirDataAngles<D> a = AirAngles(v_body);
  return {a.alpha_rad.v[0], a.alpha_rad.v[2], a.beta_rad.v[0], a.beta_rad.v[1], a.beta_rad.v[2]};
}

void AppendOutput(StateSpace& s, const std::string& name, const Eigen::RowVectorXd& row) {
  s.C.conservativeResize(s.C.rows() + 1, Eigen::NoChange);
  s.C.row(s.C.rows() - 1) = row;
  s.D.conservativeResize(s.D.rows() + 1, Eigen::NoChange);
  s.D.row(s.D.rows() - 1).setZero();
  s.outputs.push_back(name);
}

}  // namespace

StateSpace LoopPlant(const Linearization& lin, PlantAxis axis) {
  const AirDataRows d = AirDataDerivatives(lin);
  StateSpace s;
  switch (axis) {
    case PlantAxis::kLongitudinal: {  // [u w q theta]
      s = LongitudinalSubsystem(lin);
      Eigen::RowVectorXd alpha = Eigen::RowVectorXd::Zero(4);
      alpha(0) = d.alpha_u;
      alpha(1) = d.alpha_w;
      AppendOutput(s, "alpha_rad", alpha);
      break;
    }
    case PlantAxis::kLateral: {  // [v p r phi]
      s = LateralSubsystem(lin);
      Eigen::RowVectorXd beta = Eigen::RowVectorXd::Zero(4);
      beta(0) = d.beta_v;
      AppendOutput(s, "beta_rad", beta);
      break;
    }
    case PlantAxis::kFull: {  // [u v w ...]
      s = lin.AsStateSpace();
      Eigen::RowVectorXd alpha = Eigen::RowVectorXd::Zero(s.num_states()), beta = alpha;
      alpha(0) = d.alpha_u;
      alpha(2) = d.alpha_w;
      beta(0) = d.beta_u;
      beta(1) = d.beta_v;
      beta(2) = d.beta_w;
      AppendOutput(s, "alpha_rad", alpha);
      AppendOutput(s, "beta_rad", beta);
      break;
    }
  }
  return s;
}

const char* ToString(PointStatus status) {
  switch (status) {
    case PointStatus::kNotRun: return "not_run";
    case PointStatus::kAnalysed: return "analysed";
    case PointStatus::kNotTrimmed: return "not_trimmed";
    case PointStatus::kLinearizationFailed: return "linearization_failed";
  }
  return "unknown";
}

LoopAnalysis AnalyseLoop(const LoopDeclaration& declaration, const StateSpace& loop,
                         const PointAnalysisOptions& options) {
  LoopAnalysis a;
  a.declaration = declaration;
  a.loop = loop;
  const bool siso = loop.num_inputs() == 1 && loop.num_outputs() == 1;
  const bool square = loop.num_inputs() == loop.num_outputs();
  const std::string shape = std::to_string(loop.num_outputs()) + "x" + std::to_string(loop.num_inputs());
  if (options.margins) {
    if (siso) a.margins = robustness::StabilityMargins(loop);
    else a.notes.push_back("margins not computed: classical margins need a SISO loop, this one is " + shape);
  }
  if (options.disk_margins) {
    if (siso) a.disk_margins.push_back(robustness::DiskMargin(loop, options.disk_skew));
    else if (square) a.disk_margins = robustness::LoopAtATimeDiskMargins(loop, options.disk_skew);
    else a.notes.push_back("disk margins not computed: they need a square loop, this one is " + shape);
  }
  if (options.sensitivity) {
    if (square) a.sensitivity = robustness::SensitivityPeaks(loop);
    else a.notes.push_back("sensitivity peaks not computed: S = (I + L)^-1 needs a square loop, this one is " + shape);
  }
  if (options.hinf_norm) a.hinf_norm = robustness::HinfNorm(loop);
  if (options.multiloop_disk_margin) {
    MultiloopDiskMarginOptions m;
    m.skew = options.disk_skew;
    if (square && !siso) a.multiloop_disk_margin = MultiloopDiskMargin(loop, m);
    else a.notes.push_back("multiloop disk margin not computed: it needs a square loop of two channels or more, this one is " + shape);
  }
  return a;
}

FlightConditionAnalysis AnalyseFlightCondition(const AircraftModel& model, const TrimProblem& condition,
                                               const PointAnalysisOptions& options) {
  FlightConditionAnalysis r;
  r.trim = Trim(model, condition, options.solver, options.solver_options);
  if (!r.trim.ok()) {
    r.status = PointStatus::kNotTrimmed;
    r.message = "did not trim with " + std::string(ToString(options.solver)) + ": " + ToString(r.trim.solve.status) + ": " + r.trim.solve.message;
    return r;
  }
  const Eigen::VectorXd x = FlightStateAt(*r.trim.point), u = FlightInputsAt(*r.trim.point);
  try {
    r.linearization = Linearize(model, x, u, options.linearization);
    if (options.cross_check) {
      const bool primary_is_ad = options.linearization == LinearizationMethod::kAutodiff;
      r.cross_check_linearization = Linearize(
          model, x, u, primary_is_ad ? LinearizationMethod::kCentralDifference : LinearizationMethod::kAutodiff);
      r.cross_check = primary_is_ad ? CompareLinearizations(*r.cross_check_linearization, *r.linearization)
                                    : CompareLinearizations(*r.linearization, *r.cross_check_linearization);
    }
  } catch (const std::runtime_error& e) {
    r.status = PointStatus::kLinearizationFailed;
    r.message = e.what();
    return r;
  }
  r.longitudinal = LongitudinalSubsystem(*r.linearization);
  r.lateral = LateralSubsystem(*r.linearization);
  r.longitudinal_modes = LongitudinalModes(r.longitudinal);
  r.lateral_modes = LateralModes(r.lateral);
  for (const LoopDeclaration& d : options.loops)
    r.loops.push_back(AnalyseLoop(d, BuildLoop(LoopPlant(*r.linearization, d.axis), d.loop), options));
  r.status = PointStatus::kAnalysed;
  return r;
}

}  // namespace galata

#pragma once
// The point pipeline: one flight condition through trim, linearisation, modes and, for each
// declared loop, its margins, disk margins, sensitivity peaks and H-infinity norm, returned
// as one value that carries every step's evidence. CLI commands, examples, validation and
// design studies call this rather than chaining the steps themselves. Safe to call from
// several threads at once on the same model (ADR 0006).
#include <optional>
#include <string>
#include <vector>

#include "galata/analyses/aircraft_modes.hpp"
#include "galata/analyses/linearize.hpp"
#include "galata/analyses/loops.hpp"
#include "galata/analyses/multiloop_disk_margin.hpp"
#include "galata/robustness/disk_margin.hpp"
#include "galata/robustness/hinf_norm.hpp"
#include "galata/robustness/margins.hpp"
#include "galata/robustness/sensitivity.hpp"
#include "galata/analyses/trim.hpp"

namespace galata {

// Which linear model a loop is taken from.
enum class PlantAxis { kLongitudinal, kLateral, kFull };
const char* ToString(PlantAxis axis);
// "longitudinal", "lateral" or "full"; throws std::invalid_argument naming the choices.
PlantAxis ParsePlantAxis(const std::string& text);

// The plant a loop of this axis is built on: the subsystem (or the full linearisation), its
// states as outputs, then the air-data angles linearised at the trim point lin.x0 (relative to
// the air: no wind), alpha_rad = atan2(w, u) for the longitudinal and full plants and beta_rad =
// asin(v / V) for the lateral and full plants. The lateral plant's beta_rad keeps only the
// v term, as the subsystem drops u and w (both terms vanish at zero sideslip).
StateSpace LoopPlant(const Linearization& lin, PlantAxis axis);

struct LoopDeclaration {
  LoopSpec loop;
  PlantAxis axis = PlantAxis::kLateral;
};

struct PointAnalysisOptions {
  SolverId solver = SolverId::kCeres;
  SolverOptions solver_options;
  LinearizationMethod linearization = LinearizationMethod::kAutodiff;
  bool cross_check = false;  // also linearise the other way and compare the two
  std::vector<LoopDeclaration> loops;
  bool margins = true;       // classical margins (SISO loops)
  bool disk_margins = true;  // SISO, or loop at a time for a square MIMO loop
  bool sensitivity = true;   // M_S, M_T (square loops)
  bool hinf_norm = true;     // ||L||_inf
  // Simultaneous disk perturbations in every channel of a square MIMO loop, at the plant inputs
  // (L = G K with K diagonal, so L diag(f) = G diag(f) K); off by default: it costs most.
  bool multiloop_disk_margin = false;
  double disk_skew = 0.0;
};

struct LoopAnalysis {
  LoopDeclaration declaration;
  StateSpace loop;  // L, as BuildLoop made it
  std::optional<robustness::MarginReport> margins;
  std::vector<robustness::DiskMarginResult> disk_margins;  // one (SISO) or one per channel
  std::optional<robustness::SensitivityReport> sensitivity;
  std::optional<robustness::HinfNormResult> hinf_norm;
  std::optional<MultiloopDiskMarginResult> multiloop_disk_margin;
  std::vector<std::string> notes;  // an analysis asked for and not done, and why
};

enum class PointStatus {
  kNotRun,
  kAnalysed,             // trimmed, linearised, every requested analysis run (each has its status)
  kNotTrimmed,           // the trim did not converge: nothing downstream was computed
  kLinearizationFailed,  // the model could not be differentiated at the trim
};
const char* ToString(PointStatus status);

struct FlightConditionAnalysis {
  PointStatus status = PointStatus::kNotRun;
  std::string message;  // why, when not analysed
  TrimResult trim;
  std::optional<Linearization> linearization;
  std::optional<Linearization> cross_check_linearization;
  std::optional<LinearizationComparison> cross_check;
  StateSpace longitudinal, lateral;
  std::vector<Mode> longitudinal_modes, lateral_modes;
  std::vector<LoopAnalysis> loops;
  bool ok() const { return status == PointStatus::kAnalysed; }
};

// Throws std::invalid_argument for a malformed problem or a loop naming a channel the chosen
// plant lacks (UnknownChannel); every numerical outcome is a status.
FlightConditionAnalysis AnalyseFlightCondition(const AircraftModel& model, const TrimProblem& condition,
                                               const PointAnalysisOptions& options = {});

// The loop analyses alone, for a loop already built.
LoopAnalysis AnalyseLoop(const LoopDeclaration& declaration, const StateSpace& loop,
                         const PointAnalysisOptions& options);

}  // namespace galata

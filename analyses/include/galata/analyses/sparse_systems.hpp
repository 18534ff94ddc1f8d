#pragma once
// Frequency-domain analysis of large sparse systems (galata/core/sparse_state_space.hpp):
// G(s) = C (s E - A)^-1 B + D through a sparse LU of (s E - A) whose symbolic analysis is done
// once and reused at every frequency (galata/sparse_lu), the singular values over a grid, and
// the peak gain by the design route (grid, then NLopt) -- a lower bound on the H-infinity norm,
// labelled so with its band and points, and certified by the exact Hamiltonian route when the
// system is small enough to be made dense. Which route serves a system is chosen from its size
// and fill (ChooseRoute), and can be overridden. Thresholds and their measurements:
// docs/adr/0013-sparse-systems.md.
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "galata/analyses/peak_search.hpp"
#include "galata/core/sparse_state_space.hpp"
#include "galata/robustness/frequency_response.hpp"
#include "galata/robustness/hinf_norm.hpp"
#include "galata/robustness/peak.hpp"
#include "galata/robustness/singular_values.hpp"
#include "galata/sparse_lu/sparse_lu.hpp"

namespace galata {

enum class SystemRoute { kAuto, kDense, kSparse };
const char* ToString(SystemRoute route);  // "auto", "dense", "sparse"

// The automatic choice: the sparse route for at least kSparseRouteMinStates states whose A and
// E hold at most kSparseRouteMaxDensity of n^2 entries; the dense (Hessenberg) route otherwise.
inline constexpr int kSparseRouteMinStates = 100;
inline constexpr double kSparseRouteMaxDensity = 0.05;
// The exact Hamiltonian certificate runs on the dense form up to this many states.
inline constexpr int kExactCertificateMaxStates = 300;

struct RouteChoice {
  SystemRoute route = SystemRoute::kDense;  // kDense or kSparse
  bool automatic = true;                    // chosen by the rule, not by the caller
  int states = 0;
  long nonzeros = 0;     // of A and E
  double density = 0.0;  // nonzeros / n^2
  std::string reason;
};
RouteChoice ChooseRoute(const SparseStateSpace& system, SystemRoute requested);

// Whether the sparse system is known to be stable without its eigenvalues: A symmetric and
// negative definite with E the identity or symmetric positive definite (sparse LDL^T of -A and
// of E), continuous time. Otherwise not checked: the peak is still a lower bound on
// ||G||_inf (which is infinite for an unstable system), but not known to be finite.
enum class SparseStability { kNotChecked, kStableSymmetric };
const char* ToString(SparseStability s);  // "not_checked", "stable_symmetric_negative_definite"
SparseStability CheckSparseStability(const SparseStateSpace& system);

class SparseFrequencyEvaluator {
 public:
  // Analyses the pattern of (s E - A) once. Throws std::invalid_argument for a malformed system.
  explicit SparseFrequencyEvaluator(const SparseStateSpace& system);

  int num_states() const { return n_; }
  int num_inputs() const { return static_cast<int>(b_.cols()); }
  int num_outputs() const { return static_cast<int>(c_.rows()); }
  bool is_discrete() const { return sample_time_s_ > 0.0; }
  double nyquist_rad_s() const;
  std::complex<double> PointAt(double frequency_rad_s) const;  // j w or exp(j w Ts)

  struct Value {
    Eigen::MatrixXcd g;        // outputs x inputs; +inf entries at a pole (the LU is singular)
    bool pole = false;         // (s E - A) singular to working precision
    double pivot_ratio = 0.0;  // KLU's min |u_ii| / max |u_ii|
  };
  Value EvaluateAt(std::complex<double> point) const;
  Value Evaluate(double frequency_rad_s) const { return EvaluateAt(PointAt(frequency_rad_s)); }
  double SigmaMax(double frequency_rad_s) const;  // +inf at a pole

  // Estimates of the slowest and fastest modes' rates (rad/s), for the automatic band: a
  // Gershgorin bound on |lambda| of (A, E) for diagonal E, and inverse iteration at s = 0
  // (z = 1). Throws std::invalid_argument for a non-diagonal E (give the band).
  std::pair<double, double> ModeRateEstimates() const;

 private:
  int n_ = 0;
  double sample_time_s_ = 0.0;
  SparseStateSpace system_;
  std::vector<std::complex<double>> Values(std::complex<double> point) const;  // of (p E - A)
  // Overwrites x (n rows) with (p E - A)^-1 x, or (p E - A)^-T x: by the reference's pivot order
  // when its pivot growth stays within 100, by a fresh factorisation otherwise. False when the
  // matrix is singular to working precision.
  bool SolveAt(std::complex<double> point, Eigen::MatrixXcd& x, bool transpose, double* pivot_ratio) const;

  std::shared_ptr<const sparse_lu::Pattern> pattern_;
  std::vector<std::complex<double>> minus_a_;  // -A scattered into the pattern
  sparse_lu::Reference reference_;             // the pivot order every frequency reuses
  std::vector<int> a_position_, e_position_;  // where each stored entry of A, E sits in the pattern
  Eigen::SparseMatrix<std::complex<double>, Eigen::ColMajor, int> b_, c_;
  Eigen::MatrixXcd d_;
};

// G on a list of frequencies by the sparse route; method "sparse_lu/klu". A frequency on a pole
// is listed in pole_hits. The frequencies are shared among `threads` workers (0: one per core);
// the result is bit-identical whatever the number.
robustness::FrequencyResponseResult SparseFrequencyResponse(const SparseStateSpace& system,
                                                            const std::vector<double>& frequency_rad_s,
                                                            int threads = 0);

// Every singular value of G on a list of frequencies by the sparse route (+inf at a pole);
// `threads` as above.
robustness::SigmaResponse SparseSingularValues(const SparseStateSpace& system, const std::vector<double>& frequency_rad_s,
                                               int threads = 0);

// The automatic band of a sparse system: `margin_decades` beyond the estimated slowest and
// fastest mode rates (ModeRateEstimates), clipped to pi/Ts.
std::pair<double, double> SparseAutomaticBand(const SparseStateSpace& system, double margin_decades = 1.0);

struct SparsePeakOptions {
  int points_per_decade = 20;
  double margin_decades = 1.0;  // beyond the estimated extreme mode rates
  double low_rad_s = 0.0;       // explicit band (both > 0), or 0 for automatic
  double high_rad_s = 0.0;
  int seeds = 3;
  LocalSearchOptions local;
  // Certify with the exact level-set route (dense) when the system has at most this many states.
  int exact_max_states = kExactCertificateMaxStates;
  robustness::HinfNormOptions exact;
  void Validate() const;  // throws std::invalid_argument naming the field
};

struct SparsePeakResult {
  robustness::Peak grid;     // over the grid and w = 0 (and Nyquist if discrete): a lower bound
  robustness::Peak refined;  // after the local searches: a lower bound
  robustness::HinfNormResult exact;  // kNotRun above exact_max_states
  robustness::Peak peak;     // what to report: exact when certified, else `refined`
  std::vector<LocalRefinement> refinements;
  int grid_points = 0;
  std::vector<int> pole_hits;  // grid indices where (s E - A) was singular
  SparseStability stability = SparseStability::kNotChecked;
};

// sigma_max(G) over frequency by the sparse route.
SparsePeakResult SparsePeak(const SparseStateSpace& system, const SparsePeakOptions& options = {});

}  // namespace galata

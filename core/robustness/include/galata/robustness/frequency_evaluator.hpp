#pragma once
// Evaluation of G(s) = C (sI - A)^-1 B + D at many frequencies, after ONE reduction of A to
// upper Hessenberg form (A. J. Laub, "Efficient multivariable frequency response
// computations", IEEE TAC 26(2), 1981): each further frequency costs O(n^2), not O(n^3).
//
// Thread-safe: every const member may be called from several threads on one evaluator (the
// copies of a PeakQuantity share one). The solve's scratch is allocated per call and
// the poles are certified once under std::call_once (docs/adr/0006-thread-safety.md).
#include <Eigen/Core>
#include <complex>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "galata/core/state_space.hpp"
#include "galata/robustness/stability.hpp"

namespace galata::robustness {

class FrequencyEvaluator {
 public:
  // Balances A (diagonal scaling, DGEBAL) unless told not to, then reduces it to Hessenberg
  // form. Throws std::invalid_argument when the system is malformed (StateSpace::Validate).
  explicit FrequencyEvaluator(const StateSpace& system, bool balance = true);

  int num_states() const { return static_cast<int>(h_.rows()); }
  int num_inputs() const { return num_inputs_; }
  int num_outputs() const { return num_outputs_; }
  TimeDomain domain() const {
    return sample_time_s_ > 0.0 ? TimeDomain::kDiscrete : TimeDomain::kContinuous;
  }
  bool is_discrete() const { return domain() == TimeDomain::kDiscrete; }
  double sample_time_s() const { return sample_time_s_; }
  // The highest meaningful frequency: pi / Ts for a discrete system, +inf otherwise.
  double nyquist_rad_s() const;

  // The point of the s- or z-plane at which a frequency is evaluated: j w or exp(j w Ts).
  std::complex<double> PointAt(double frequency_rad_s) const;

  // G at a frequency, outputs x inputs. At a pole on the imaginary axis (unit circle) the
  // entries are not finite.
  Eigen::MatrixXcd Evaluate(double frequency_rad_s) const;
  // G at an arbitrary point s (continuous) or z (discrete).
  Eigen::MatrixXcd EvaluateAt(std::complex<double> point) const;
  // dG/d(omega), from G'(s) = -C (sI - A)^-2 B with two further Hessenberg solves.
  Eigen::MatrixXcd Derivative(double frequency_rad_s) const;
  // The value approached as omega -> infinity (continuous: D). Discrete: G at Nyquist.
  Eigen::MatrixXcd ValueAtInfinity() const;

  // Eigenvalues of A, certified for stability (stability.hpp); computed on first use, once.
  const Eigen::VectorXcd& Poles() const;
  const StabilityCertificate& Stability() const;
  // True when the frequency's point lies within a pole's error bound (stability.hpp) of that
  // pole, or within rounding of it: G is infinite there or not meaningful to working precision.
  bool NearPole(double frequency_rad_s) const;

  // The reduced realisation (H, B, C, D) with H upper Hessenberg, in working coordinates:
  // continuous, G(s) = C (p I - H)^-1 B + D at p = s / frequency_scale(); discrete, the delta
  // form, G(z) = C (p I - H)^-1 B + D at p = z - 1 (H is similar to A - I). When the system
  // has more outputs than inputs it is the realisation of the transpose G^T, which has the
  // same singular values (transposed() says which).
  const Eigen::MatrixXd& hessenberg() const { return h_; }
  const Eigen::MatrixXd& input_matrix() const { return b_; }
  const Eigen::MatrixXd& output_matrix() const { return c_; }
  const Eigen::MatrixXd& feedthrough() const { return d_; }
  bool transposed() const { return transposed_; }
  // sigma: 1 unless A is far from unit scale (a power of four; always 1 in discrete time).
  double frequency_scale() const { return frequency_scale_; }
  // The working point p of a frequency (j w / sigma, or z - 1 without cancellation).
  std::complex<double> WorkingPoint(double frequency_rad_s) const;

 private:
  struct Scratch;  // a call's right-hand sides and workspace (frequency_evaluator.cpp)
  // The certificate, computed on first use; copies of the evaluator share it.
  struct StabilityCache {
    std::once_flag once;
    std::optional<StabilityCertificate> value;
  };

  // Z = (pI - H^T)^-1 R, the columns of R in scratch's (rr, ri), overwritten. Returns false
  // if singular.
  bool Solve(std::complex<double> point, int columns, Scratch& scratch) const;
  Eigen::MatrixXcd EvaluateReduced(std::complex<double> point) const;
  std::complex<double> ToWorkingPoint(std::complex<double> point) const;

  int num_inputs_ = 0;
  int num_outputs_ = 0;
  double sample_time_s_ = 0.0;
  bool transposed_ = false;
  double frequency_scale_ = 1.0;
  Eigen::MatrixXd working_;  // the balanced working matrix before the Hessenberg reduction
  Eigen::MatrixXd h_, b_, c_, d_;
  Eigen::MatrixXd h_rows_;  // H^T stored column-major: column j is row j of H
  std::shared_ptr<StabilityCache> stability_ = std::make_shared<StabilityCache>();
};

}  // namespace galata::robustness

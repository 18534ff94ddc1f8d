#pragma once
// A frequency-domain gain whose peak over frequency is sought: sigma_max(G), the sensitivity
// peak M_S, the complementary sensitivity peak M_T, or the peak of S + (skew - 1)/2 I whose
// reciprocal is the disk margin. Each is evaluated frequency by frequency AND has a
// state-space realisation whose sigma_max is the same function, for the exact level-set
// check. It is a value: copies share the (immutable) reduced systems.
#include <memory>
#include <string>

#include "galata/core/state_space.hpp"
#include "galata/robustness/frequency_evaluator.hpp"

namespace galata::robustness {

enum class PeakKind { kSigmaMax, kSensitivity, kComplementarySensitivity, kDiskMargin };
const char* ToString(PeakKind kind);

class PeakQuantity {
 public:
  // sigma_max(G(jw)).
  static PeakQuantity SigmaMax(const StateSpace& system);
  // sigma_max(S) = 1 / sigma_min(I + L(jw)): no inverse is formed.
  static PeakQuantity Sensitivity(const StateSpace& loop);
  // sigma_max(T) with T(jw) found by solving (I + L) T = L.
  static PeakQuantity ComplementarySensitivity(const StateSpace& loop);
  // sigma_max(S + (skew - 1)/2 I), evaluated from its closed-loop state-space realisation.
  static PeakQuantity DiskMargin(const StateSpace& loop, double skew);

  PeakKind kind() const { return kind_; }
  double skew() const { return skew_; }
  TimeDomain domain() const { return source_->domain(); }
  bool is_discrete() const { return source_->is_discrete(); }
  double nyquist_rad_s() const { return source_->nyquist_rad_s(); }

  double Evaluate(double frequency_rad_s) const;  // +inf at a pole on the axis
  // Continuous time: the limit as w -> infinity. Discrete time: the value at Nyquist.
  double ValueAtInfinity() const;

  const FrequencyEvaluator& source() const { return *source_; }
  const FrequencyEvaluator& realization() const { return *realization_; }

 private:
  PeakQuantity(PeakKind kind, double skew, std::shared_ptr<const FrequencyEvaluator> source,
               std::shared_ptr<const FrequencyEvaluator> realization);
  double FromValue(const Eigen::MatrixXcd& value, bool from_realization) const;

  PeakKind kind_;
  double skew_;
  std::shared_ptr<const FrequencyEvaluator> source_;
  std::shared_ptr<const FrequencyEvaluator> realization_;
};

}  // namespace galata::robustness

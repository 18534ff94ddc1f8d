#pragma once
// Asymptotic stability of a state matrix, decided with the rounding accounted for.
//
// The eigenvalues come from the balanced matrix (DGEEVX: a permutation and a diagonal
// scaling by powers of two, both exact). An eigenvalue that the permutation isolates is a
// diagonal entry of the permuted matrix and carries no error; every other eigenvalue i
// carries the first-order error bound eps ||A_bal||_1 / s_i of the LAPACK Users' Guide
// (section 4.8), s_i its reciprocal condition number, raised to the spread of a cluster of
// computed eigenvalues (a k-fold defective eigenvalue splits by about ||A|| eps^(1/k)) and
// capped by Elsner's bound on the spectral variation. A verdict is given only where the bounds
// decide it: stable when every eigenvalue is inside the stability region by more than its
// bound, unstable when one is outside by more than its bound, on the boundary when one sits
// exactly on it with a zero bound; otherwise floating point cannot decide, and says so.
//
// Discrete systems are given in delta form, F = A - I, so that poles near z = 1 (sampled
// integrators, slow modes) keep their digits: z = 1 + mu and |z| < 1 iff 2 Re mu + |mu|^2 < 0.
#include <Eigen/Core>
#include <string>

#include "galata/core/evidence.hpp"

namespace galata::robustness {

enum class StabilityVerdict {
  kStable,        // every pole inside by more than its error bound
  kUnstable,      // a pole outside by more than its error bound
  kOnBoundary,    // a pole exactly on the boundary with a zero error bound (an exact integrator)
  kNotCertified,  // a pole within its error bound of the boundary: floating point cannot decide
};
const char* ToString(StabilityVerdict verdict);  // "stable", "unstable", "on_boundary", "not_certified"

struct StabilityCertificate {
  bool ok = false;  // false when the eigenvalue solver failed (verdict is then kNotCertified)
  StabilityVerdict verdict = StabilityVerdict::kNotCertified;
  TimeDomain domain = TimeDomain::kContinuous;
  Eigen::VectorXcd poles;        // s-plane (continuous) or z-plane (discrete)
  Eigen::VectorXd error_bounds;  // on each pole; 0 for a pole the balancing isolated
  // The eigenvalues of the matrix certified: the poles, or z - 1 for the delta form.
  Eigen::VectorXcd working_eigenvalues;
  // The pole that decides the verdict (the one nearest the boundary when stable), its signed
  // distance to the boundary (positive inside: -Re s, or 1 - |z|) and its error bound.
  Eigen::Index decisive = -1;
  double decisive_distance = 0.0;
  double decisive_bound = 0.0;
  // max Re s (continuous) or max |z| (discrete); -inf / 0 without poles.
  double spectral_abscissa = 0.0;

  bool stable() const { return verdict == StabilityVerdict::kStable; }
  // One sentence with the figures, e.g. "stable: every pole is inside by more than its error
  // bound (nearest: -1e-12 + 0j at distance 1e-12, error bound 0)".
  std::string Describe() const;
};

// Continuous time: the poles are the eigenvalues of `a`.
StabilityCertificate CertifyContinuousStability(const Eigen::MatrixXd& a);
// Discrete time, from the delta form F = A - I: the poles are 1 + eig(F).
StabilityCertificate CertifyDiscreteStability(const Eigen::MatrixXd& a_minus_identity);
// Either, from A itself (the delta form is formed here: exact for entries of A in [0.5, 2]).
StabilityCertificate CertifyStability(const Eigen::MatrixXd& a, TimeDomain domain);

}  // namespace galata::robustness

#pragma once
// Loops closed by negative unit feedback, u = r - y around a square loop transfer L.
#include <Eigen/Core>

#include "galata/core/state_space.hpp"
#include "galata/robustness/stability.hpp"

namespace galata::robustness {

// True when I + D is invertible (reciprocal condition number above 1e-13), so that the
// closed loop exists. Throws std::invalid_argument if the loop is malformed or not square.
bool IsWellPosedLoop(const StateSpace& loop);

// A - B (I + D)^-1 C, the closed-loop state matrix. Throws std::invalid_argument when the
// loop is malformed, not square or not well posed.
Eigen::MatrixXd ClosedLoopStateMatrix(const StateSpace& loop);

struct ClosedLoopStability {
  bool well_posed = false;
  bool stable = false;             // certified: every pole inside by more than its error bound
  bool ok = false;                 // false when the eigenvalue solver failed
  double spectral_abscissa = 0.0;  // max Re(pole) (continuous) or max |pole| (discrete)
  Eigen::VectorXcd poles;
  StabilityCertificate certificate;  // the verdict and its figures (stability.hpp)
  StabilityVerdict verdict() const { return certificate.verdict; }
};
ClosedLoopStability CheckClosedLoopStability(const StateSpace& loop);

// Realisations of S = (I + L)^-1, T = L (I + L)^-1 = I - S and S + (skew - 1)/2 I (the gain
// whose peak is the reciprocal of the disk margin, Seiler, Packard & Gahinet 2020).
// Each throws std::invalid_argument unless the loop is square and well posed.
StateSpace SensitivitySystem(const StateSpace& loop);
StateSpace ComplementarySensitivitySystem(const StateSpace& loop);
StateSpace DiskMarginSystem(const StateSpace& loop, double skew);

// The SISO loop seen at one channel when it is broken and every other channel stays closed:
// L_i = L_ii - L_ir (I + L_rr)^-1 L_ri. Throws std::invalid_argument for a bad channel or a
// loop whose remaining channels are not well posed.
StateSpace BreakLoop(const StateSpace& loop, int channel);
// False when closing every channel but `channel` is not well posed (I + D_rr singular), so
// that BreakLoop would throw.
bool CanBreakLoop(const StateSpace& loop, int channel);

}  // namespace galata::robustness

#pragma once
// The five classical aircraft modes, identified by which states take part in each mode
// (participation factors), never by frequency: a lightly damped phugoid can be faster than a
// short period on an unusual configuration, and a frequency rule would swap their labels.
//   longitudinal [u w q theta]: phugoid ~ speed and pitch attitude (u, theta);
//                               short period ~ incidence and pitch rate (w, q)
//   lateral [v p r phi]:        Dutch roll ~ sideslip and yaw rate (v, r);
//                               roll subsidence ~ roll rate (p); spiral ~ bank angle (phi)
#include <vector>

#include "galata/core/modal.hpp"
#include "galata/core/state_space.hpp"

namespace galata {

// Modal analysis of a 4-state longitudinal or lateral subsystem (states named as
// LongitudinalSubsystem/LateralSubsystem name them), each mode labelled. Labels are assigned
// jointly, each used at most once, to maximise the total participation score.
std::vector<Mode> LongitudinalModes(const StateSpace& longitudinal);
std::vector<Mode> LateralModes(const StateSpace& lateral);

// The mode with the given label, or nullptr.
const Mode* FindMode(const std::vector<Mode>& modes, const std::string& label);

}  // namespace galata

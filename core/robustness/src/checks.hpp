#pragma once
// Input checks and the stability rule shared by the robustness entry points (internal).
#include <Eigen/Core>

#include "galata/core/state_space.hpp"

namespace galata::robustness::detail {

// StateSpace::Validate, with the caller's name in front of its message.
void ValidateSystem(const StateSpace& system, const char* caller);


}  // namespace galata::robustness::detail

#include "checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace galata::robustness::detail {

void ValidateSystem(const StateSpace& system, const char* caller) {
  try {
    system.Validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(caller) + ": " + e.what());
  }
}


}  // namespace galata::robustness::detail

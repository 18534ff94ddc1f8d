#pragma once
// Small loops the robustness cases build from their published definitions.
#include <cmath>
#include <vector>

#include "galata/core/state_space.hpp"

namespace galata::validation {

// Controllable companion form of num/den (coefficients highest power first, den monic).
StateSpace Companion(std::vector<double> num, const std::vector<double>& den);

// L = 25 / (s^3 + 10 s^2 + 10 s + 10), the example loop of Seiler, Packard & Gahinet 2020.
inline StateSpace TutorialLoop() { return Companion({25.0}, {1.0, 10.0, 10.0, 10.0}); }

// The first-order system (a, b, c, d); sample_time_s = ts (0 for continuous time).
StateSpace Scalar(double a, double b, double c, double d, double ts = 0.0);

inline double Rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace galata::validation

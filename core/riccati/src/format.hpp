#pragma once
// Numbers in messages: %.*g with a stated number of significant digits (never
// std::to_string(double), whose fixed six decimals print 1e-300 as 0.000000).
#include <complex>
#include <cstdio>
#include <string>

namespace galata::riccati::detail {

inline std::string Sig(double v, int digits = 3) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

inline std::string Sig(std::complex<double> z, int digits = 3) {
  return Sig(z.real(), digits) + (z.imag() < 0.0 ? " - " : " + ") + Sig(std::abs(z.imag()), digits) +
         "i";
}

}  // namespace galata::riccati::detail

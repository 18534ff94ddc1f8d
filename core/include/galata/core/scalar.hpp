#pragma once
// Helpers for code templated on the scalar type (double, or an automatic-differentiation
// number: galata::Dual, core/dual.hpp, whose value is the member `a`).
#include <type_traits>

namespace galata {

template <typename T>
double ValueOf(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(x);
  } else {
    return x.a;
  }
}

}  // namespace galata

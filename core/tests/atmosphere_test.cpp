#include "galata/core/atmosphere.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace galata {
namespace {

// A minimal forward-mode number, enough to show the atmosphere is written for any scalar
// type and differentiates correctly (dual numbers are exercised in solvers/ and analyses/).
struct Dual {
  double a = 0.0, d = 0.0;
  Dual() = default;
  explicit Dual(double v, double dv = 0.0) : a(v), d(dv) {}
};
Dual operator+(Dual x, Dual y) { return Dual(x.a + y.a, x.d + y.d); }
Dual operator-(Dual x, Dual y) { return Dual(x.a - y.a, x.d - y.d); }
Dual operator-(Dual x) { return Dual(-x.a, -x.d); }
Dual operator*(Dual x, Dual y) { return Dual(x.a * y.a, x.d * y.a + x.a * y.d); }
Dual operator/(Dual x, Dual y) { return Dual(x.a / y.a, (x.d * y.a - x.a * y.d) / (y.a * y.a)); }
Dual exp(Dual x) { return Dual(std::exp(x.a), std::exp(x.a) * x.d); }
Dual sqrt(Dual x) { return Dual(std::sqrt(x.a), x.d / (2 * std::sqrt(x.a))); }
Dual pow(Dual x, Dual y) {
  const double v = std::pow(x.a, y.a);
  return Dual(v, v * (y.d * std::log(x.a) + y.a * x.d / x.a));
}

TEST(Ussa1976, SeaLevelIsTheStandardsDefiningState) {
  const auto p = ussa1976::At(0.0);
  EXPECT_EQ(p.temperature_K, 288.15);
  EXPECT_EQ(p.pressure_Pa, 101325.0);
  EXPECT_NEAR(p.density_kg_m3, 1.2250, 5e-5);
  EXPECT_EQ(p.geopotential_altitude_m, 0.0);
}

TEST(Ussa1976, GeopotentialFollowsEquation18) {
  // H = r0 Z / (r0 + Z): the model's ceiling, 86 km geometric, is 84852.05 m'.
  EXPECT_NEAR(ussa1976::GeopotentialFromGeometric(86000.0), 84852.0458, 1e-4);
  EXPECT_NEAR(ussa1976::TopGeopotential_m(), 84852.0458, 1e-4);
}

TEST(Ussa1976, RefusesAltitudesOutsideTheEnvelope) {
  EXPECT_THROW(ussa1976::At(-5000.1), OutOfEnvelopeError);
  EXPECT_THROW(ussa1976::At(86000.1), OutOfEnvelopeError);
  EXPECT_THROW(ussa1976::At(std::numeric_limits<double>::quiet_NaN()), OutOfEnvelopeError);
  EXPECT_THROW(ussa1976::At(std::numeric_limits<double>::infinity()), OutOfEnvelopeError);
  EXPECT_NO_THROW(ussa1976::At(-5000.0));
  EXPECT_NO_THROW(ussa1976::At(86000.0));
}

TEST(Ussa1976, OutOfEnvelopeMessageNamesTheAltitudeAndTheEnvelope) {
  try {
    ussa1976::At(90000.0);
    FAIL() << "no exception";
  } catch (const OutOfEnvelopeError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("90000"), std::string::npos) << m;
    EXPECT_NE(m.find("86000"), std::string::npos) << m;
    EXPECT_NE(m.find("not extrapolated"), std::string::npos) << m;
  }
}

TEST(Ussa1976, IsTemplatedOnTheScalarTypeAndDifferentiatesExactly) {
  // In the troposphere dT/dZ = L dH/dZ with dH/dZ = (r0 / (r0 + Z))^2.
  const double z = 3000.0;
  const auto p = ussa1976::At(Dual(z, 1.0));
  const double r0 = ussa1976::kEffectiveEarthRadius_m;
  const double dh_dz = (r0 / (r0 + z)) * (r0 / (r0 + z));
  EXPECT_NEAR(p.temperature_K.d, -6.5e-3 * dh_dz, 1e-15);
  EXPECT_EQ(p.temperature_K.a, ussa1976::At(z).temperature_K);
  // Hydrostatic balance dP/dH = -g0 rho, so dP/dZ = -g0 rho dH/dZ.
  EXPECT_NEAR(p.pressure_Pa.d, -ussa1976::kStandardGravity_m_s2 * p.density_kg_m3.a * dh_dz,
              1e-9 * std::abs(p.pressure_Pa.d));
}

TEST(Ussa1976, ViscosityFollowsSutherlandsLaw) {
  const auto p = ussa1976::At(0.0);
  const double t = 288.15;
  EXPECT_DOUBLE_EQ(p.dynamic_viscosity_Pa_s, 1.458e-6 * t * std::sqrt(t) / (t + 110.4));
}

}  // namespace
}  // namespace galata

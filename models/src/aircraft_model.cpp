#include "galata/models/aircraft_model.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace galata {

void AircraftModel::Validate() const {
  auto fail = [this](const std::string& what) {
    throw std::invalid_argument("AircraftModel '" + name + "': " + what);
  };
  auto positive = [&](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v)) fail(std::string(what) + " must be positive and finite");
  };
  positive(geometry.wing_area_m2, "wing area");
  positive(geometry.wing_span_m, "wing span");
  positive(geometry.mean_aerodynamic_chord_m, "mean aerodynamic chord");
  positive(gravity_m_s2, "gravity");
  try {
    mass.Validate();
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  auto ordered = [&](double lo, double hi, const char* what) {
    if (!(lo <= hi)) fail(std::string(what) + ": the minimum exceeds the maximum");
  };
  ordered(limits.elevator_min_rad, limits.elevator_max_rad, "elevator limits");
  ordered(limits.aileron_min_rad, limits.aileron_max_rad, "aileron limits");
  ordered(limits.rudder_min_rad, limits.rudder_max_rad, "rudder limits");
  ordered(thrust.min_thrust_N, thrust.max_thrust_N, "thrust limits");
  if (thrust.min_thrust_N < 0.0) fail("minimum thrust must not be negative");
  positive(flight_condition.airspeed_m_s, "flight condition airspeed");
  if (!(std::abs(center_of_mass_aft_m) <= geometry.mean_aerodynamic_chord_m))
    fail("the centre of mass must lie within one mean aerodynamic chord of the derivatives' reference point");
}

}  // namespace galata

// libFuzzer target: the aircraft-model loader on arbitrary bytes.
#include <cmath>
#include <initializer_list>

#include "fuzz_support.hpp"
#include "galata/models/model_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return galata::fuzz::FuzzLoader(data, size, galata::LoadAircraftModelText, [](const galata::AircraftModel& m) {
    m.Validate();
    const auto& d = m.aero;
    for (double v : {m.geometry.wing_area_m2, m.geometry.wing_span_m, m.geometry.mean_aerodynamic_chord_m,
                     m.mass.mass_kg, m.thrust.incidence_rad, m.thrust.max_thrust_N, d.reference_alpha_rad,
                     d.CL_ref, d.CD_ref, d.Cm_ref, d.CL_alpha, d.Cm_q, d.Cn_r, d.Cn_rudder, m.limits.rudder_max_rad,
                     m.flight_condition.altitude_m, m.flight_condition.airspeed_m_s,
                     m.flight_condition.flight_path_angle_rad})
      galata::fuzz::Require(std::isfinite(v), "every number of a model is finite");
  });
}

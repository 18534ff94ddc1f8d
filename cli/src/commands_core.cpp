#include <iostream>

#include "capabilities.hpp"
#include "galata/core/atmosphere.hpp"
#include "galata/validation/registry.hpp"

namespace galata::cli {

const char* ToString(CapabilityState s) {
  switch (s) {
    case CapabilityState::kValidated: return "implemented, validated";
    case CapabilityState::kSelfConsistent: return "implemented, self-consistent";
    case CapabilityState::kUnvalidated: return "implemented, unvalidated";
    case CapabilityState::kNotImplemented: return "not implemented";
  }
  return "unknown";
}

const std::vector<Capability>& Capabilities() {
  static const std::vector<Capability> all = [] {
    std::vector<Capability> v;
    for (auto group : {CoreCapabilities, FlightCapabilities, SimulationCapabilities, RobustnessCapabilities,
                       RiccatiCapabilities, StudyCapabilities}) {
      auto g = group();
      v.insert(v.end(), g.begin(), g.end());
    }
    return v;
  }();
  return all;
}

namespace {

Command AttachCapabilities(CLI::App& parent) {
  auto* app = parent.add_subcommand("capabilities", "List what galata can do and how far each part is validated");
  auto format = std::make_shared<std::string>();
  AddFormatOption(app, *format, {"table", "json"}, "table");
  return {app, [format](std::ostream& out) {
            if (ParseFormat(*format) == Format::kJson) {
              nlohmann::json j = nlohmann::json::array();
              for (const auto& c : Capabilities())
                j.push_back({{"name", c.name}, {"summary", c.summary}, {"state", ToString(c.state)},
                             {"validated_by", c.validated_by}});
              out << j.dump(2) << "\n";
              return kExitSuccess;
            }
            std::size_t w = 0;
            for (const auto& c : Capabilities()) w = std::max(w, c.name.size());
            for (const auto& c : Capabilities()) {
              out << c.name << std::string(w + 2 - c.name.size(), ' ') << ToString(c.state);
              std::string by;
              for (const auto& id : c.validated_by) by += (by.empty() ? "" : ", ") + id;
              out << (by.empty() ? "" : "  [" + by + "]") << "\n    " << c.summary << "\n";
            }
            return kExitSuccess;
          }};
}

Command AttachAtmosphere(CLI::App& parent) {
  auto* app = parent.add_subcommand("atmosphere", "U.S. Standard Atmosphere 1976 at geometric altitudes (-5 km to 86 km)");
  auto altitudes = std::make_shared<std::vector<double>>();
  auto format = std::make_shared<std::string>();
  app->add_option("--altitude-m", *altitudes, "Geometric altitude(s), m")->required()->expected(1, 1000);
  AddFormatOption(app, *format, {"table", "json", "csv"}, "table");
  return {app, [altitudes, format](std::ostream& out) {
            std::vector<ussa1976::Properties<double>> rows;
            for (double z : *altitudes) rows.push_back(ussa1976::At(RequireFinite("--altitude-m", z)));
            switch (ParseFormat(*format)) {
              case Format::kJson: {
                nlohmann::json j = nlohmann::json::array();
                for (const auto& p : rows)
                  j.push_back({{"geometric_altitude_m", p.geometric_altitude_m},
                               {"geopotential_altitude_m", p.geopotential_altitude_m},
                               {"temperature_k", p.temperature_K},
                               {"pressure_pa", p.pressure_Pa},
                               {"density_kg_m3", p.density_kg_m3},
                               {"speed_of_sound_m_s", p.speed_of_sound_m_s},
                               {"dynamic_viscosity_pa_s", p.dynamic_viscosity_Pa_s}});
                out << j.dump(2) << "\n";
                break;
              }
              case Format::kCsv:
                out << "geometric_altitude_m,temperature_k,pressure_pa,density_kg_m3,speed_of_sound_m_s,dynamic_viscosity_pa_s\n";
                for (const auto& p : rows)
                  out << Num(p.geometric_altitude_m, 17) << "," << Num(p.temperature_K, 17) << "," << Num(p.pressure_Pa, 17)
                      << "," << Num(p.density_kg_m3, 17) << "," << Num(p.speed_of_sound_m_s, 17) << ","
                      << Num(p.dynamic_viscosity_Pa_s, 17) << "\n";
                break;
              default:
                out << "   altitude_m   temperature_K     pressure_Pa   density_kg_m3  sound_m_s   viscosity_Pa_s\n";
                for (const auto& p : rows) {
                  char line[200];
                  std::snprintf(line, sizeof line, "%13.1f %15.3f %15.6g %15.6g %10.3f %16.6g\n", p.geometric_altitude_m,
                                p.temperature_K, p.pressure_Pa, p.density_kg_m3, p.speed_of_sound_m_s,
                                p.dynamic_viscosity_Pa_s);
                  out << line;
                }
            }
            return kExitSuccess;
          }};
}

Command AttachVerification(CLI::App& parent) {
  auto* app = parent.add_subcommand("verification", "Print the validation cases, their status and measured figures");
  auto format = std::make_shared<std::string>();
  AddFormatOption(app, *format, {"table", "markdown"}, "table");
  return {app, [format](std::ostream& out) {
            if (ParseFormat(*format) == Format::kMarkdown) out << validation::RenderMarkdown();
            else out << validation::RenderSummaryTable();
            return kExitSuccess;
          }};
}

}  // namespace

std::vector<Capability> CoreCapabilities() {
  return {
      {"capabilities", "this list", CapabilityState::kSelfConsistent, {}, AttachCapabilities},
      {"atmosphere", "U.S. Standard Atmosphere 1976: T, p, rho, a, mu from -5 to 86 km", CapabilityState::kValidated,
       {"atmosphere.table1", "atmosphere.layers"}, AttachAtmosphere},
      {"verification", "the validation registry and its measured figures (docs/VERIFICATION.md)",
       CapabilityState::kSelfConsistent, {}, AttachVerification},
  };
}

}  // namespace galata::cli

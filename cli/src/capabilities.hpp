#pragma once
// The capability registry the CLI dispatches through: each capability names its command,
// states honestly how far it is validated, lists the validation cases behind that claim, and
// attaches its subcommand. `galata capabilities` prints this table; a test reconciles it with
// the validation registry.
#include <functional>
#include <string>
#include <vector>

#include "cli_common.hpp"

namespace galata::cli {

enum class CapabilityState { kValidated, kSelfConsistent, kUnvalidated, kNotImplemented };
const char* ToString(CapabilityState s);

struct Capability {
  std::string name;
  std::string summary;
  CapabilityState state = CapabilityState::kNotImplemented;
  std::vector<std::string> validated_by;     // validation case ids
  std::function<Command(CLI::App&)> attach;  // empty when not implemented
};

const std::vector<Capability>& Capabilities();

// Capability groups, each defined beside its commands.
std::vector<Capability> CoreCapabilities();
std::vector<Capability> FlightCapabilities();
std::vector<Capability> RobustnessCapabilities();
std::vector<Capability> RiccatiCapabilities();
std::vector<Capability> SimulationCapabilities();
std::vector<Capability> StudyCapabilities();

// galata-trim's options and behaviour, shared with `galata trim`.
Command AttachTrim(CLI::App& parent, bool as_subcommand);

}  // namespace galata::cli

#pragma once
// Loading aircraft models and linear systems from galata's YAML files. The loaders are strict:
// unknown, missing or duplicate keys, wrong types, NaN/Inf, numbers that do not fit a normal
// double, wrong matrix sizes and values that cannot be physical are refused, and so are files
// that are not one plain YAML document of UTF-8 text (type tags, anchors and aliases, a second
// document), with an InputError reading `file:line: key: problem`. Each *Text variant reads
// the text of a file with the same checks; `display_name` stands for the path in messages.
#include <string>

#include "galata/core/state_space.hpp"
#include "galata/models/aircraft_model.hpp"

namespace galata {

AircraftModel LoadAircraftModel(const std::string& path);
AircraftModel LoadAircraftModelText(const std::string& text, const std::string& display_name);

// A system file: A, B, C, D as lists of rows; optional states/inputs/outputs names and
// sample_time_s (discrete time when present and positive).
StateSpace LoadSystemFile(const std::string& path);
StateSpace LoadSystemText(const std::string& text, const std::string& display_name);
// A Riccati problem file: `type: continuous|discrete`, `A`, `B`, `Q`, `R` as lists of rows,
// optional `S` (cross term, n x m) and `E` (descriptor, n x n). Sizes, symmetry of Q and R,
// finiteness and unknown keys are checked; solvability is the solver's business.
struct RiccatiProblemFile {
  TimeDomain domain = TimeDomain::kContinuous;
  Eigen::MatrixXd A, B, Q, R, S, E;  // S, E empty when absent
  std::string description;
  int e_line = 0;  // the line of the key E, for a caller that refuses a descriptor (0: absent)
};
RiccatiProblemFile LoadRiccatiProblemFile(const std::string& path);
RiccatiProblemFile LoadRiccatiProblemText(const std::string& text, const std::string& display_name);

// Writes a system file that LoadSystemFile reads back exactly (values at 17 significant digits),
// `comment` as its first lines; SystemFileText returns the text that WriteSystemFile writes.
void WriteSystemFile(const StateSpace& system, const std::string& path, const std::string& comment);
std::string SystemFileText(const StateSpace& system, const std::string& comment);

}  // namespace galata

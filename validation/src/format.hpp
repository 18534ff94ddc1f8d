#pragma once
#include <string>

#include "galata/reporting/text.hpp"

namespace galata::validation {

// %.*g with the given significant figures (the reporting library's number format: "inf", and
// "n/a" for a value not computed): locale-independent and deterministic.
inline std::string Sig(double v, int figures = 4) { return reporting::Num(v, figures); }
inline std::string Percent(double relative, int figures = 2) { return Sig(100.0 * relative, figures) + "%"; }

}  // namespace galata::validation

#pragma once
// Numbers in messages: with their significant digits (never std::to_string's fixed six
// decimals, which prints 1e-9 as 0.000000), "inf", "-inf" or "nan".
#include <string>

namespace galata {

std::string FormatNumber(double value, int significant = 6);

}  // namespace galata

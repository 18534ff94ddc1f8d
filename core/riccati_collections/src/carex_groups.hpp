#pragma once
// What the CAREX generator's files share: carex.cpp (groups 1 to 3, the collection) and
// carex_group4.cpp (group 4, the examples of scalable size).
#include <string>

#include "galata/riccati_collections/benchmark_example.hpp"

namespace galata::riccati::detail {

inline constexpr const char* kCarexFunction = "MakeCarex";

BenchmarkExample Start(int group, int number, const std::string& title);  // a CAREX example
[[noreturn]] void Reject(const std::string& id, const std::string& why);  // invalid_argument
void NoParameters(const std::string& id, const ExampleParameters& p);

BenchmarkExample CarexGroup4(int number, const ExampleParameters& p);

}  // namespace galata::riccati::detail

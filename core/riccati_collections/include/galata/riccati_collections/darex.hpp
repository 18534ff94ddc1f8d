#pragma once
// DAREX, 19 examples: 1.1-1.13 parameter-free, 2.1-2.5 parameter-dependent, 4.1 scalable.
#include <vector>

#include "galata/riccati_collections/benchmark_example.hpp"

namespace galata::riccati {

BenchmarkExample MakeDarex(int group, int number, const ExampleParameters& parameters = {});
std::vector<BenchmarkExample> DarexDefaults();
std::vector<BenchmarkExample> DarexValidationSet();

}  // namespace galata::riccati

#pragma once
// CAREX, 21 examples in four groups: 1.1-1.6 parameter-free, 2.1-2.9 parameter-dependent,
// 3.1-3.2 scalable, 4.1-4.4 parameter-dependent and scalable.
#include <vector>

#include "galata/riccati_collections/benchmark_example.hpp"

namespace galata::riccati {

// Throws std::invalid_argument for an unknown example or a parameter the definition excludes
// (e.g. epsilon = 0 where BB01AD divides by it).
BenchmarkExample MakeCarex(int group, int number, const ExampleParameters& parameters = {});

// The 21 examples at their default parameters, in collection order.
std::vector<BenchmarkExample> CarexDefaults();
// The defaults plus the extreme parameters and further sizes the validation runs.
std::vector<BenchmarkExample> CarexValidationSet();

}  // namespace galata::riccati

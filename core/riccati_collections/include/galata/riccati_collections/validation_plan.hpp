#pragma once
// How the collections are validated: the routes each example is solved with, the test name of
// each (example, route) instance, the residual gate, and the documented cases where an
// explicitly chosen route refuses an example that has a solution (kAuto never does).
#include <string>
#include <vector>

#include "galata/riccati/options.hpp"
#include "galata/riccati_collections/benchmark_example.hpp"

namespace galata::riccati {

// CAREX: kAuto, kHamiltonianSchur, kExtendedPencil; DAREX: kAuto, kCayleySchur, kExtendedPencil,
// kDoubling.
std::vector<RiccatiMethod> ValidationRoutes(Collection collection);
// "Auto", "Hamiltonian", "Cayley", "Pencil", "Doubling"
std::string RouteName(RiccatiMethod method);

// "CAREX_2_1_epsilon_1e_06_default_Auto": the parameter name of the validation test.
std::string ValidationInstanceName(const BenchmarkExample& example, RiccatiMethod route);
// The full gtest names behind the registry cases.
std::vector<std::string> ValidationTestNames(Collection collection);

// The normalized-residual gate: 1e-13, except where the floor of a double-precision X lies
// above it (CAREX 2.2: 1e-12 at epsilon = 1e-8, 1e-10 at epsilon = 1e-12; the floor is
// measured by CarexValidation.Example22ResidualIsAtTheFloorOfDoublePrecision).
double ResidualGate(const BenchmarkExample& example);

// An explicit route that refuses an example with a solution: the Hamiltonian Schur form on
// CAREX 2.4 at epsilon = 1e-8 (its subspace is accurate to 1e-8 only, and the closed-loop
// margin is 1.4e-8), the Cayley transform on DAREX 1.7 (z = -1 nearly an eigenvalue) and on
// DAREX 4.1 at n = 200 and r = 1e-6 (nilpotent closed loop: first-order radii meaningless),
// and the doubling: outside its domain (R not positive definite: DAREX 1.1, 1.2, 1.4;
// Q - S R^-1 S' indefinite: CAREX 1.3, 1.4, 2.5; R ill conditioned: CAREX 2.2 at epsilon <=
// 1e-8), on CAREX 2.1 at epsilon = 0 (an eigenvalue on the axis, refused unclassified), on
// CAREX 2.8 (no convergence in 30 steps), and on CAREX 2.4 at epsilon = 1e-8, 2.6 at epsilon =
// 1e9 and 4.1 at n >= 21 (an X that does not stabilise, or one above the 1e-13 the doubling's
// answers must meet). kAuto falls back to the direct routes on all of them.
bool KnownRouteLimitation(const BenchmarkExample& example, RiccatiMethod route);

// The outcome an explicit route must reach: the example's own, except where a route resolves
// what the direct routes cannot. DAREX 2.5 at tau = 1e10 (margin sqrt(5)/tau = 2.2e-10, below
// the spread of the pencil's eigenvalue pair at z = 1 that QZ must separate) is solved by the
// doubling, which never separates them: DarexValidation.Example25MarginIsSqrtFiveOverTau checks
// that answer against the closed form.
ExpectedOutcome RouteExpectation(const BenchmarkExample& example, RiccatiMethod route);

}  // namespace galata::riccati

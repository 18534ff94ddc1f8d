#include "galata/riccati_collections/validation_plan.hpp"

#include "galata/riccati_collections/carex.hpp"
#include "galata/riccati_collections/darex.hpp"

namespace galata::riccati {

std::vector<RiccatiMethod> ValidationRoutes(Collection collection) {
  if (collection == Collection::kCarex)
    return {RiccatiMethod::kAuto, RiccatiMethod::kHamiltonianSchur, RiccatiMethod::kExtendedPencil,
            RiccatiMethod::kDoubling};
  return {RiccatiMethod::kAuto, RiccatiMethod::kCayleySchur, RiccatiMethod::kExtendedPencil,
          RiccatiMethod::kDoubling};
}

std::string RouteName(RiccatiMethod method) {
  switch (method) {
    case RiccatiMethod::kAuto: return "Auto";
    case RiccatiMethod::kHamiltonianSchur: return "Hamiltonian";
    case RiccatiMethod::kCayleySchur: return "Cayley";
    case RiccatiMethod::kExtendedPencil: return "Pencil";
    case RiccatiMethod::kDoubling: return "Doubling";
  }
  return "Unknown";
}

std::string ValidationInstanceName(const BenchmarkExample& example, RiccatiMethod route) {
  return example.Identifier() + "_" + RouteName(route);
}

std::vector<std::string> ValidationTestNames(Collection collection) {
  const bool carex = collection == Collection::kCarex;
  const std::string prefix = carex ? "Carex/CarexValidation.SolvesOrRefusesAsTheMathematicsRequires/"
                                   : "Darex/DarexValidation.SolvesOrRefusesAsTheMathematicsRequires/";
  std::vector<std::string> names;
  for (const BenchmarkExample& e : carex ? CarexValidationSet() : DarexValidationSet())
    for (RiccatiMethod route : ValidationRoutes(collection))
      names.push_back(prefix + ValidationInstanceName(e, route));
  return names;
}

double ResidualGate(const BenchmarkExample& example) {
  if (example.collection == Collection::kCarex && example.group == 2 && example.number == 2 &&
      !example.parameters.empty()) {
    const double eps = example.parameters[0].value;
    if (eps > 0.0 && eps <= 1e-10) return 1e-10;
    if (eps > 0.0 && eps <= 1e-6) return 1e-12;
  }
  return 1e-13;
}

bool KnownRouteLimitation(const BenchmarkExample& example, RiccatiMethod route) {
  const std::string id = example.Identifier();
  if (route == RiccatiMethod::kHamiltonianSchur) return id == "CAREX_2_4_epsilon_1e_08";
  if (route == RiccatiMethod::kCayleySchur)
    return id == "DAREX_1_7" || id == "DAREX_4_1_r_1_n_200" || id == "DAREX_4_1_r_1e_06_n_100";
  if (route == RiccatiMethod::kDoubling) {
    static const char* const refused[] = {
        // outside its domain: R not positive definite, Q - S R^-1 S' indefinite, R ill
        // conditioned
        "DAREX_1_1", "DAREX_1_2", "DAREX_1_4", "CAREX_1_3", "CAREX_1_4",
        "CAREX_2_5_epsilon_0_default", "CAREX_2_5_epsilon_1e_06", "CAREX_2_5_epsilon_1",
        "CAREX_2_2_epsilon_1e_08_default", "CAREX_2_2_epsilon_1e_12",
        // an eigenvalue on the axis (no solution): non-finite iterates, no classification
        "CAREX_2_1_epsilon_0",
        // no convergence in 30 steps
        "CAREX_2_8_epsilon_1e_06_default", "CAREX_2_8_epsilon_1e_05",
        // a closed loop that is not stable, or a residual above 1e-13
        "CAREX_2_4_epsilon_1e_08", "CAREX_2_6_epsilon_1e_09", "CAREX_4_1_q_1_r_1_n_21_default",
        "CAREX_4_1_q_1_r_1_n_25"};
    for (const char* r : refused)
      if (id == r) return true;
  }
  return false;
}

ExpectedOutcome RouteExpectation(const BenchmarkExample& example, RiccatiMethod route) {
  if (route == RiccatiMethod::kDoubling &&
      example.Identifier() == "DAREX_2_5_tau_1e_10_D_1_K_1_r_0_25")
    return ExpectedOutcome::kStabilisingSolution;
  return example.expected;
}

}  // namespace galata::riccati

// The optimisation route to the stabilising Riccati solution (maximal trace over the Riccati
// inequality, through Ipopt) against the direct Schur/QZ solver on the small examples.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "galata/validation/riccati_by_optimisation.hpp"

namespace galata::validation {
namespace {

const std::vector<RiccatiRouteComparison>& Comparisons() {
  static const std::vector<RiccatiRouteComparison> all = CompareRiccatiRoutesOnSmallExamples();
  return all;
}

TEST(RiccatiByOptimisation, CoversTheSmallExamplesOfBothCollections) {
  const std::vector<RiccatiRouteComparison>& all = Comparisons();
  int carex = 0, darex = 0;
  for (const auto& c : all) {
    EXPECT_LE(c.n, 4) << c.label;
    (c.label.rfind("CAREX", 0) == 0 ? carex : darex) += 1;
  }
  EXPECT_GE(carex, 5);
  EXPECT_GE(darex, 5);
}

TEST(RiccatiByOptimisation, WhereIpoptConvergesItAgreesWithTheDirectSolver) {
  for (const auto& c : Comparisons()) {
    ASSERT_TRUE(c.direct_solved) << c.label;
    if (c.ipopt_status != SolveStatus::kConverged) continue;  // checked below
    EXPECT_LE(c.relative_difference, c.agreement_bound) << c.label;
    EXPECT_LT(c.ipopt_normalized_residual, 1e-12) << c.label;
  }
}

TEST(RiccatiByOptimisation, TheWellScaledExamplesConvergeAndTheOthersSaySoWhenTheyDoNot) {
  // The route runs through the generic adaptor: finite-difference Jacobians and a Lagrangian
  // Hessian by second differences. It reaches the maximal solution on the well-scaled examples; on
  // the badly scaled ones (parameters 1e-6 .. 1e8) it runs out of iterations or stalls, and
  // must report that rather than an X.
  const std::vector<std::string> must_converge = {"CAREX 1.1", "CAREX 1.2", "CAREX 1.3", "DAREX 1.3"};
  for (const auto& c : Comparisons()) {
    const bool required = std::find(must_converge.begin(), must_converge.end(), c.label) != must_converge.end();
    if (required) EXPECT_EQ(c.ipopt_status, SolveStatus::kConverged) << c.label << " " << c.ipopt_native_status;
    if (c.ipopt_status != SolveStatus::kConverged) {
      EXPECT_TRUE(std::isnan(c.relative_difference)) << c.label;
      EXPECT_FALSE(c.ipopt_native_status.empty()) << c.label;
    }
  }
}

}  // namespace
}  // namespace galata::validation

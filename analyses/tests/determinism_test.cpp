#include <cstring>

#include <gtest/gtest.h>

#include "galata/models/model_file.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "galata/analyses/linearize.hpp"
#include "galata/analyses/trim.hpp"

namespace galata {
namespace {

TEST(Determinism, TrimAndLinearisationAreBitIdenticalAcrossRepeats) {
  const AircraftModel m = LoadAircraftModel(galata::testing::SourcePath("models/nt33a/nt33a-fc1.yaml"));
  for (SolverId solver : EquationSolvers()) {
    const TrimProblem p = TrimProblem::Make(m, Manoeuvre::kTurnByBank, 0.0, 70.0, 0.0, 0.3);
    const TrimResult a = Trim(m, p, solver), b = Trim(m, p, solver);
    ASSERT_TRUE(a.ok() && b.ok()) << solver;
    EXPECT_EQ(std::memcmp(a.point->z.data(), b.point->z.data(), sizeof(a.point->z)), 0) << solver;
    for (auto method : {LinearizationMethod::kAutodiff, LinearizationMethod::kCentralDifference}) {
      const Linearization la = Linearize(m, FlightStateAt(*a.point), FlightInputsAt(*a.point), method);
      const Linearization lb = Linearize(m, FlightStateAt(*b.point), FlightInputsAt(*b.point), method);
      EXPECT_EQ(std::memcmp(la.A.data(), lb.A.data(), sizeof(double) * la.A.size()), 0) << solver;
    }
  }
}

}  // namespace
}  // namespace galata

#include "nlopt/local_maximize.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace galata::solver_nlopt {
namespace {

double Parabola(const std::vector<double>& x) {
  return 2.0 - (x[0] - 0.3) * (x[0] - 0.3) - 4.0 * (x[1] + 0.2) * (x[1] + 0.2);
}

TEST(MaximizeLocally, FindsTheMaximumOfAParabolaWithEveryAlgorithm) {
  for (LocalAlgorithm a : {LocalAlgorithm::kBobyqa, LocalAlgorithm::kCobyla,
                           LocalAlgorithm::kNelderMead, LocalAlgorithm::kSubplex}) {
    LocalSearchOptions o;
    o.algorithm = a;
    o.max_evaluations = 2000;
    const LocalMaximizeResult r = MaximizeLocally(Parabola, {0.9, 0.5}, {-1, -1}, {1, 1}, o);
    EXPECT_EQ(r.status, SolveStatus::kConverged) << ToString(a) << ": " << r.native_status;
    EXPECT_NEAR(r.x[0], 0.3, 1e-6) << ToString(a);
    EXPECT_NEAR(r.x[1], -0.2, 1e-6) << ToString(a);
    EXPECT_NEAR(r.value, Parabola(r.x), 0.0);  // the value belongs to the point reported
    EXPECT_GT(r.evaluations, 0);
    EXPECT_EQ(r.method, std::string("NLopt ") + ToString(a));
    EXPECT_EQ(r.outcome(), Outcome::kOk);
  }
}

TEST(MaximizeLocally, StaysWithinTheBounds) {
  const LocalMaximizeResult r =
      MaximizeLocally([](const std::vector<double>& x) { return x[0]; }, {0.1}, {-1.0}, {0.5});
  EXPECT_NEAR(r.x[0], 0.5, 1e-9);
  EXPECT_LE(r.x[0], 0.5);
}

TEST(MaximizeLocally, AThrowingObjectiveStopsTheRunWithoutAnExceptionEscaping) {
  int calls = 0;
  const auto objective = [&](const std::vector<double>& x) {
    if (++calls > 5) throw std::runtime_error("model evaluation failed");
    return -(x[0] - 0.3) * (x[0] - 0.3);
  };
  LocalMaximizeResult r;
  EXPECT_NO_THROW(r = MaximizeLocally(objective, {0.9}, {-1.0}, {1.0}));
  EXPECT_EQ(r.status, SolveStatus::kNumericalFailure);
  EXPECT_EQ(r.native_status, "FORCED_STOP");
  EXPECT_NE(r.message.find("model evaluation failed"), std::string::npos);
  EXPECT_EQ(r.evaluations, 5);
  EXPECT_TRUE(std::isfinite(r.value));  // the best of the five evaluations that succeeded
}

TEST(MaximizeLocally, ANonFiniteObjectiveValueStopsTheRun) {
  const LocalMaximizeResult r =
      MaximizeLocally([](const std::vector<double>& x) { return x[0] > 0.5 ? std::nan("") : x[0]; },
                      {0.4}, {0.0}, {1.0});
  EXPECT_EQ(r.status, SolveStatus::kNumericalFailure);
  EXPECT_NE(r.message.find("nan"), std::string::npos);
  EXPECT_LE(r.x[0], 0.5);
}

TEST(MaximizeLocally, AnExhaustedBudgetIsAStatusNotASuccess) {
  LocalSearchOptions o;
  o.max_evaluations = 3;
  const LocalMaximizeResult r = MaximizeLocally(Parabola, {0.9, 0.5}, {-1, -1}, {1, 1}, o);
  EXPECT_EQ(r.status, SolveStatus::kMaxIterations);
  EXPECT_EQ(r.native_status, "MAXEVAL_REACHED");
  EXPECT_EQ(r.evaluations, 3);
}

TEST(MaximizeLocally, RejectsMalformedInputNamingTheProblem) {
  const auto f = [](const std::vector<double>& x) { return x[0]; };
  auto message = [&](auto call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message([&] {
              MaximizeLocally(f, {0.0}, {0.0, 0.0}, {1.0});
            }).find("MaximizeLocally: start has 1 entries, lower 2"),
            std::string::npos);
  EXPECT_NE(message([&] { MaximizeLocally(f, {2.0}, {0.0}, {1.0}); }).find("outside"),
            std::string::npos);
  EXPECT_NE(message([&] { MaximizeLocally(f, {std::nan("")}, {0.0}, {1.0}); }).find("not finite"),
            std::string::npos);
  LocalSearchOptions o;
  o.initial_step = {0.1, 0.1};
  EXPECT_NE(message([&] { MaximizeLocally(f, {0.5}, {0.0}, {1.0}, o); }).find("initial_step"),
            std::string::npos);
}

}  // namespace
}  // namespace galata::solver_nlopt

#include "nlopt/nlopt_status.hpp"

#include <gtest/gtest.h>
#include <nlopt.h>

#include <set>

namespace galata::solver_nlopt {
namespace {

// The expected mapping, entry by entry, written against NLopt's own enumerators.
TEST(NloptStatus, EveryNativeResultMapsThroughTheTable) {
  const struct {
    nlopt_result native;
    SolveStatus expected;
  } cases[] = {
      {NLOPT_SUCCESS, SolveStatus::kConverged},
      {NLOPT_STOPVAL_REACHED, SolveStatus::kConverged},
      {NLOPT_FTOL_REACHED, SolveStatus::kConverged},
      {NLOPT_XTOL_REACHED, SolveStatus::kConverged},
      {NLOPT_MAXEVAL_REACHED, SolveStatus::kMaxIterations},
      {NLOPT_MAXTIME_REACHED, SolveStatus::kMaxIterations},
      {NLOPT_FAILURE, SolveStatus::kNumericalFailure},
      {NLOPT_INVALID_ARGS, SolveStatus::kInvalidProblem},
      {NLOPT_OUT_OF_MEMORY, SolveStatus::kNumericalFailure},
      {NLOPT_ROUNDOFF_LIMITED, SolveStatus::kStalled},
      {NLOPT_FORCED_STOP, SolveStatus::kNumericalFailure},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(MapNloptStatus(c.native), c.expected) << nlopt_result_to_string(c.native);
    EXPECT_STREQ(NloptStatusName(c.native), nlopt_result_to_string(c.native));
  }
  EXPECT_EQ(NloptStatusTable().size(), std::size(cases));
}

TEST(NloptStatus, TheTableCoversEveryResultNloptDefinesExactlyOnce) {
  std::set<int> seen;
  for (const NloptStatusMapping& m : NloptStatusTable()) EXPECT_TRUE(seen.insert(m.native).second);
  for (int code = NLOPT_FORCED_STOP; code < NLOPT_NUM_RESULTS; ++code)
    if (code != 0) EXPECT_EQ(seen.count(code), 1u) << "native result " << code;
}

TEST(NloptStatus, AnUnknownCodeIsANumericalFailure) {
  EXPECT_EQ(MapNloptStatus(42), SolveStatus::kNumericalFailure);
  EXPECT_STREQ(NloptStatusName(42), "UNKNOWN");
}

}  // namespace
}  // namespace galata::solver_nlopt

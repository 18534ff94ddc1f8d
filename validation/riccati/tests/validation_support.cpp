#include "validation_support.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "galata/riccati_collections/benchmark_report.hpp"
#include "galata/riccati_collections/carex.hpp"
#include "galata/riccati_collections/darex.hpp"
#include "galata/riccati_collections/validation_plan.hpp"
#include "galata/testing/matrix_compare.hpp"

namespace galata::riccati::testing {

namespace {
constexpr double kEps = 2.220446049250313e-16;

const std::vector<BenchmarkExample>& Set(Collection collection) {
  static const std::vector<BenchmarkExample> carex = CarexValidationSet();
  static const std::vector<BenchmarkExample> darex = DarexValidationSet();
  return collection == Collection::kCarex ? carex : darex;
}

RiccatiOptions Route(RiccatiMethod method) {
  RiccatiOptions o;
  o.method = method;
  return o;
}

// The closed loop of X computed here, independently of the solver's own verification
// (Eigen's eigenvalue solver rather than LAPACK's).
double IndependentMargin(const BenchmarkExample& e, const Eigen::MatrixXd& X) {
  Eigen::MatrixXd K;
  if (e.collection == Collection::kCarex) {
    K = e.R.llt().solve(e.B.transpose() * X);
  } else {
    const Eigen::MatrixXd S = e.S.size() ? e.S : Eigen::MatrixXd::Zero(e.n(), e.m());
    K = (e.R + e.B.transpose() * X * e.B).fullPivLu().solve(e.B.transpose() * X * e.A +
                                                             S.transpose());
  }
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(e.A - e.B * K, false).eigenvalues();
  return e.collection == Collection::kCarex ? -ev.real().maxCoeff() : 1.0 - ev.cwiseAbs().maxCoeff();
}

bool IsRefusal(RiccatiStatus s) {
  return s == RiccatiStatus::kEigenvaluesOnBoundary || s == RiccatiStatus::kNotStabilisable ||
         s == RiccatiStatus::kNotDetectable || s == RiccatiStatus::kNoStabilisingSolution ||
         s == RiccatiStatus::kSingularR || s == RiccatiStatus::kIndefiniteR ||
         s == RiccatiStatus::kNumericalFailure || s == RiccatiStatus::kResidualTooLarge ||
         s == RiccatiStatus::kNotFoundToAccuracy;
}

}  // namespace

std::vector<Instance> Instances(Collection collection) {
  std::vector<Instance> out;
  for (const BenchmarkExample& e : Set(collection))
    for (RiccatiMethod route : ValidationRoutes(collection)) out.push_back({&e, route});
  return out;
}

std::string InstanceName(const ::testing::TestParamInfo<Instance>& info) {
  return ValidationInstanceName(*info.param.example, info.param.route);
}

void CheckInstance(const Instance& instance) {
  const BenchmarkExample& e = *instance.example;
  const BenchmarkRun run = RunBenchmarkExample(e, Route(instance.route));
  const RiccatiResult& r = run.result;
  SCOPED_TRACE(e.label + " via " + RouteName(instance.route) + ": " + ToString(r.status) + ", " +
               r.message + " [" + r.method + "]");
  if (KnownRouteLimitation(e, instance.route)) {
    // A documented limit of an explicitly chosen route: it must refuse, never answer wrongly.
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.solution.has_value());
    EXPECT_TRUE(IsRefusal(r.status));
    return;
  }
  switch (RouteExpectation(e, instance.route)) {
    case ExpectedOutcome::kStabilisingSolution: {
      ASSERT_TRUE(r.ok());
      const Eigen::MatrixXd& X = *r.solution;
      EXPECT_LE(r.residual, ResidualGate(e));
      EXPECT_TRUE(galata::testing::MatrixNear(X, X.transpose(), 0.0, 0.0));
      EXPECT_GT(r.stability_margin, 0.0);
      EXPECT_GT(IndependentMargin(e, X), 0.0);
      if (run.relative_error) {
        // First-order forward error: condition x residual (safety factor 10), plus rounding
        // of the reference itself.
        EXPECT_LE(*run.relative_error, 10.0 * r.condition_estimate * r.residual + 4.0 * kEps)
            << "condition " << r.condition_estimate << ", residual " << r.residual;
      }
      break;
    }
    case ExpectedOutcome::kNoStabilisingSolution:
      EXPECT_FALSE(r.ok());
      EXPECT_FALSE(r.solution.has_value());
      if (e.expected_status) {
        EXPECT_EQ(r.status, *e.expected_status)
            << "expected " << ToString(*e.expected_status) << ": " << e.expectation;
      }
      break;
    case ExpectedOutcome::kBeyondDoublePrecision:
      EXPECT_FALSE(r.ok()) << e.expectation;
      EXPECT_FALSE(r.solution.has_value());
      EXPECT_TRUE(IsRefusal(r.status));
      break;
  }
}

void CheckRoutesAgree(const BenchmarkExample& e, RiccatiMethod a, RiccatiMethod b) {
  const BenchmarkRun ra = RunBenchmarkExample(e, Route(a)), rb = RunBenchmarkExample(e, Route(b));
  if (!ra.result.ok() || !rb.result.ok()) return;  // refusals are checked elsewhere
  const Eigen::MatrixXd& Xa = *ra.result.solution;
  const Eigen::MatrixXd& Xb = *rb.result.solution;
  const double difference = (Xa - Xb).norm() / Xb.norm();
  const double allowed = 10.0 * (ra.result.condition_estimate * ra.result.residual +
                                 rb.result.condition_estimate * rb.result.residual) +
                         4.0 * kEps;
  EXPECT_LE(difference, allowed) << e.label << ": " << RouteName(a) << " vs " << RouteName(b);
}

}  // namespace galata::riccati::testing

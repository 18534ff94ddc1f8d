// Properties over a family of deterministic pseudo-random problems: every answer is symmetric,
// stabilising and has a rounding-level residual; the routes agree; a state transformation
// transforms the solution by congruence.
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "galata/riccati/care.hpp"
#include "galata/riccati/dare.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "test_support.hpp"

namespace galata::riccati {
namespace {

using Eigen::MatrixXd;
using galata::testing::MatrixNear;

struct Problem {
  MatrixXd A, B, Q, R;
};

Problem Random(int n, int m, unsigned seed, bool discrete) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto fill = [&](int r, int c) {
    MatrixXd M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = u(gen);
    return M;
  };
  // Spectral radius about 1 (continuous: shifted left by 0.5, discrete: scaled to 0.9), so a
  // few modes are unstable; m = 2 + n / 5 inputs keep (A, B) far from uncontrollable.
  Problem p;
  p.A = discrete ? MatrixXd(fill(n, n) * 0.9 / std::sqrt(n))
                 : MatrixXd(fill(n, n) / std::sqrt(n) - 0.5 * MatrixXd::Identity(n, n));
  p.B = fill(n, m);
  const MatrixXd C = fill(n, n);
  p.Q = C.transpose() * C / n + 1e-2 * MatrixXd::Identity(n, n);
  const MatrixXd D = fill(m, m);
  p.R = D.transpose() * D + 0.5 * MatrixXd::Identity(m, m);
  return p;
}

TEST(CareProperty, RandomProblemsGiveSymmetricStabilisingSolutionsOnEveryRoute) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const int n = 3 + static_cast<int>(seed) * 3, m = 2 + n / 5;
    const Problem p = Random(n, m, seed, false);
    MatrixXd reference;
    for (auto method : {RiccatiMethod::kHamiltonianSchur, RiccatiMethod::kExtendedPencil}) {
      RiccatiOptions o;
      o.method = method;
      const RiccatiResult r = SolveCare(p.A, p.B, p.Q, p.R, o);
      ASSERT_TRUE(r.ok()) << "seed " << seed << ": " << r.message;
      EXPECT_LT(r.residual, 1e-14) << "seed " << seed;
      EXPECT_TRUE(MatrixNear(*r.solution, r.solution->transpose(), 0.0, 0.0));
      EXPECT_LT(testing::MaxRealPart(p.A - p.B * *r.gain), 0.0);
      // Two routes differ by at most their forward errors, condition * residual each.
      if (reference.size() == 0) reference = *r.solution;
      else
        EXPECT_TRUE(MatrixNear(*r.solution, reference, 0.0, 20.0 * r.condition_estimate * 1e-14))
            << "seed " << seed;
    }
  }
}

TEST(DareProperty, RandomProblemsGiveSymmetricStabilisingSolutionsOnEveryRoute) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const int n = 3 + static_cast<int>(seed) * 3, m = 2 + n / 5;
    const Problem p = Random(n, m, 100 + seed, true);
    MatrixXd reference;
    for (auto method :
         {RiccatiMethod::kCayleySchur, RiccatiMethod::kExtendedPencil, RiccatiMethod::kDoubling}) {
      RiccatiOptions o;
      o.method = method;
      const RiccatiResult r = SolveDare(p.A, p.B, p.Q, p.R, o);
      ASSERT_TRUE(r.ok()) << "seed " << seed << ": " << r.message;
      EXPECT_LT(r.residual, 1e-14) << "seed " << seed;
      EXPECT_LT(testing::SpectralRadius(p.A - p.B * *r.gain), 1.0);
      if (reference.size() == 0) reference = *r.solution;
      else
        EXPECT_TRUE(MatrixNear(*r.solution, reference, 0.0, 20.0 * r.condition_estimate * 1e-14))
            << "seed " << seed;
    }
  }
}

// Issue 17, item 4: one coefficient at a time at an extreme but finite scale, the others at
// their base values (CARE a = b = q = r = e = 1; DARE a = 2, b = q = r = e = 1), solved on
// every route that applies and compared with the scalar closed forms (in long double). The
// DARE's A goes to 1e100 only: at 1e155 its X, about a^2, is not representable.
struct ScalarCase {
  const char* name;
  long double a, b, q, r, e;
};

void ExpectScalarClosedForm(const RiccatiResult& res, const testing::ScalarClosedForm& exact,
                            double open_loop_scale) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  ASSERT_TRUE(res.ok()) << ToString(res.status) << ": " << res.message;
  const double x = static_cast<double>(exact.x), pole = static_cast<double>(exact.pole);
  const double bound =
      10.0 * res.condition_estimate * std::max(res.residual, kEps) + 4.0 * kEps;
  EXPECT_LE(std::abs((*res.solution)(0, 0) - x), bound * std::abs(x))
      << "X = " << (*res.solution)(0, 0) << ", closed form " << x;
  // The pole a - bK cancels when bK is close to a: absolute rounding of the open loop's scale.
  EXPECT_NEAR(res.closed_loop_eigenvalues(0).real(), pole,
              1e-13 * std::abs(pole) + 8.0 * kEps * open_loop_scale);
  EXPECT_TRUE(std::isfinite(res.condition_estimate));
  EXPECT_TRUE(std::isfinite(res.residual_floor_estimate));
  EXPECT_EQ(res.message.find("inf"), std::string::npos) << res.message;
}

MatrixXd Scalar(long double v) { return MatrixXd::Constant(1, 1, static_cast<double>(v)); }

TEST(CareProperty, ExtremeScalesOfEachCoefficientGiveTheClosedFormOnEveryRoute) {
  const ScalarCase cases[] = {
      {"a = 1e155", 1e155L, 1, 1, 1, 1},   {"a = -1e155", -1e155L, 1, 1, 1, 1},
      {"b = 1e150", 1, 1e150L, 1, 1, 1},   {"b = 1e-150", 1, 1e-150L, 1, 1, 1},
      {"q = 1e150", 1, 1, 1e150L, 1, 1},   {"q = 1e-150", 1, 1, 1e-150L, 1, 1},
      {"r = 1e150", 1, 1, 1, 1e150L, 1},   {"r = 1e-300", 1, 1, 1, 1e-300L, 1},
      {"e = 1e150", 1, 1, 1, 1, 1e150L},   {"e = 1e-150", 1, 1, 1, 1, 1e-150L}};
  for (const ScalarCase& k : cases) {
    const bool descriptor = k.e != 1.0L;
    const MatrixXd E = descriptor ? Scalar(k.e) : MatrixXd();
    for (auto method : {RiccatiMethod::kAuto, RiccatiMethod::kHamiltonianSchur,
                        RiccatiMethod::kExtendedPencil}) {
      if (descriptor && method == RiccatiMethod::kHamiltonianSchur) continue;
      SCOPED_TRACE(std::string(k.name) + " via " + ToString(method));
      RiccatiOptions o;
      o.method = method;
      const RiccatiResult r =
          SolveCare(Scalar(k.a), Scalar(k.b), Scalar(k.q), Scalar(k.r), MatrixXd(), E, o);
      ExpectScalarClosedForm(r, testing::ScalarCare(k.a, k.b, k.q, k.r, k.e),
                             static_cast<double>(std::abs(k.a / k.e)));
    }
  }
}

TEST(DareProperty, ExtremeScalesOfEachCoefficientGiveTheClosedFormOnEveryRoute) {
  const ScalarCase cases[] = {
      {"a = 1e100", 1e100L, 1, 1, 1, 1},   {"a = 1e-150", 1e-150L, 1, 1, 1, 1},
      {"b = 1e150", 2, 1e150L, 1, 1, 1},   {"b = 1e-150", 2, 1e-150L, 1, 1, 1},
      {"q = 1e150", 2, 1, 1e150L, 1, 1},   {"q = 1e-150", 2, 1, 1e-150L, 1, 1},
      {"r = 1e150", 2, 1, 1, 1e150L, 1},   {"r = 1e-300", 2, 1, 1, 1e-300L, 1},
      {"e = 1e100", 2, 1, 1, 1, 1e100L},   {"e = 1e-150", 2, 1, 1, 1, 1e-150L}};
  for (const ScalarCase& k : cases) {
    const bool descriptor = k.e != 1.0L;
    const MatrixXd E = descriptor ? Scalar(k.e) : MatrixXd();
    for (auto method : {RiccatiMethod::kAuto, RiccatiMethod::kCayleySchur,
                        RiccatiMethod::kExtendedPencil}) {
      if (descriptor && method == RiccatiMethod::kCayleySchur) continue;
      SCOPED_TRACE(std::string(k.name) + " via " + ToString(method));
      RiccatiOptions o;
      o.method = method;
      const RiccatiResult r =
          SolveDare(Scalar(k.a), Scalar(k.b), Scalar(k.q), Scalar(k.r), MatrixXd(), E, o);
      if (method == RiccatiMethod::kCayleySchur && !r.ok()) {
        // An explicit Cayley transform may be too ill conditioned at these scales (kAuto
        // never uses it on a scalar equation): it must then refuse without a certified label.
        EXPECT_TRUE(r.status == RiccatiStatus::kNumericalFailure ||
                    r.status == RiccatiStatus::kNotFoundToAccuracy)
            << ToString(r.status) << ": " << r.message;
        continue;
      }
      ExpectScalarClosedForm(r, testing::ScalarDare(k.a, k.b, k.q, k.r, k.e),
                             static_cast<double>(std::abs(k.a / k.e)));
    }
  }
}

TEST(CareProperty, StateTransformationTransformsTheSolutionByCongruence) {
  // x = T z: (T^-1 A T, T^-1 B, T'QT) has the solution T'XT.
  const Problem p = Random(6, 2, 7, false);
  MatrixXd T = MatrixXd::Identity(6, 6);
  for (int i = 0; i < 6; ++i) T(i, (i + 1) % 6) = 0.5 * (i + 1);
  const MatrixXd Ti = T.inverse();
  const RiccatiResult x = SolveCare(p.A, p.B, p.Q, p.R);
  const RiccatiResult z = SolveCare(Ti * p.A * T, Ti * p.B, T.transpose() * p.Q * T, p.R);
  ASSERT_TRUE(x.ok() && z.ok());
  EXPECT_TRUE(MatrixNear(*z.solution, T.transpose() * *x.solution * T, 0.0, 1e-12));
}

TEST(DareProperty, StateTransformationTransformsTheSolutionByCongruence) {
  const Problem p = Random(6, 2, 8, true);
  MatrixXd T = MatrixXd::Identity(6, 6);
  for (int i = 0; i < 6; ++i) T(i, (i + 2) % 6) = -0.3 * (i + 1);
  const MatrixXd Ti = T.inverse();
  const RiccatiResult x = SolveDare(p.A, p.B, p.Q, p.R);
  const RiccatiResult z = SolveDare(Ti * p.A * T, Ti * p.B, T.transpose() * p.Q * T, p.R);
  ASSERT_TRUE(x.ok() && z.ok());
  EXPECT_TRUE(MatrixNear(*z.solution, T.transpose() * *x.solution * T, 0.0, 1e-12));
}

TEST(RiccatiProperty, ConditionEstimateBoundsTheEffectOfAPerturbation) {
  // First order: ||dX|| / ||X|| <= kappa * (relative change of the terms). Perturb Q by a
  // relative 1e-8 and check the change of X is within the estimate (times a safety of 10).
  const Problem p = Random(8, 2, 21, false);
  const RiccatiResult x = SolveCare(p.A, p.B, p.Q, p.R);
  ASSERT_TRUE(x.ok());
  const double delta = 1e-8;
  const RiccatiResult y = SolveCare(p.A, p.B, p.Q * (1.0 + delta), p.R);
  ASSERT_TRUE(y.ok());
  const double change = (*y.solution - *x.solution).norm() / x.solution->norm();
  EXPECT_LE(change, 10.0 * x.condition_estimate * delta);
  EXPECT_GT(x.condition_estimate, 0.0);
}

}  // namespace
}  // namespace galata::riccati

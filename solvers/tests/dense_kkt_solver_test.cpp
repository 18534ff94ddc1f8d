// The dense KKT factorization behind Ipopt's MA27 interface: solutions, inertia and MA27's
// error conventions, then its use by the Ipopt adaptor.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "galata/models/model_file.hpp"
#include "galata/problems/trim_catalogue.hpp"
#include "galata/analyses/trim.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "ipopt/dense_kkt_solver.hpp"

namespace galata {
namespace {

using namespace ipopt_detail;

struct Triplets {
  int n = 0;
  std::vector<int> rows, cols;  // 1-based, as Ipopt passes them
  std::vector<double> values;
};

// The lower triangle of M, every third entry given in the upper triangle instead and every
// fifth split in two duplicates (MA27 sums them).
Triplets ToTriplets(const Eigen::MatrixXd& M) {
  Triplets t;
  t.n = static_cast<int>(M.rows());
  int k = 0;
  for (int j = 0; j < t.n; ++j)
    for (int i = j; i < t.n; ++i, ++k) {
      if (M(i, j) == 0.0 && i != j) continue;
      const bool upper = k % 3 == 1;
      auto push = [&](double v) {
        t.rows.push_back(upper ? j + 1 : i + 1);
        t.cols.push_back(upper ? i + 1 : j + 1);
        t.values.push_back(v);
      };
      if (k % 5 == 2) {
        push(0.25 * M(i, j));
        push(0.75 * M(i, j));
      } else {
        push(M(i, j));
      }
    }
  return t;
}

// Runs MA27's three phases the way Ipopt's interface does (workspace five times the request).
struct Factorization {
  int info_ad[20] = {}, info_bd[20] = {};
  std::vector<double> a;
  std::vector<int> iw;
  int n = 0;

  explicit Factorization(const Triplets& t) : n(t.n) {
    int icntl[30];
    double cntl[5];
    DenseMa27Id(icntl, cntl);
    int nz = static_cast<int>(t.values.size()), nsteps = 0, iflag = 0, liw0 = 2 * (2 * nz + 3 * n + 1);
    std::vector<int> iw0(liw0), ikeep(3 * n), iw1(2 * n);
    double ops = 0.0;
    DenseMa27Ad(&n, &nz, t.rows.data(), t.cols.data(), iw0.data(), &liw0, ikeep.data(), iw1.data(), &nsteps,
                &iflag, icntl, cntl, info_ad, &ops);
    if (info_ad[0] != 0) return;
    int la = 5 * info_ad[4], liw = 5 * info_ad[5], maxfrt = 0;
    a.assign(la, 0.0);
    iw.assign(liw, 0);
    std::copy(t.values.begin(), t.values.end(), a.begin());
    DenseMa27Bd(&n, &nz, t.rows.data(), t.cols.data(), a.data(), &la, iw.data(), &liw, ikeep.data(), &nsteps,
                &maxfrt, iw1.data(), icntl, cntl, info_bd);
  }
  Eigen::VectorXd Solve(const Eigen::VectorXd& b) {
    Eigen::VectorXd x = b;
    int la = static_cast<int>(a.size()), liw = static_cast<int>(iw.size()), maxfrt = 1, nsteps = 1, icntl[30] = {};
    double w = 0.0, info[20] = {};
    int iw1 = 0;
    DenseMa27Cd(&n, a.data(), &la, iw.data(), &liw, &w, &maxfrt, x.data(), &iw1, &nsteps, icntl, info);
    return x;
  }
};

Eigen::MatrixXd Kkt(const Eigen::MatrixXd& H, const Eigen::MatrixXd& J) {
  const int n = static_cast<int>(H.rows()), m = static_cast<int>(J.rows());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = H;
  K.bottomLeftCorner(m, n) = J;
  K.topRightCorner(n, m) = J.transpose();
  return K;
}

double BackwardError(const Eigen::MatrixXd& K, const Eigen::VectorXd& x, const Eigen::VectorXd& b) {
  return (K * x - b).norm() / (K.norm() * x.norm() + b.norm());
}

TEST(DenseKktSolver, SolvesAKktSystemGivenAsTripletsAndReportsItsInertia) {
  Eigen::MatrixXd H(3, 3), J(2, 3);
  H << 4, 1, 0, 1, 3, 1, 0, 1, 2;  // positive definite
  J << 1, 2, 3, 0, 1, -1;          // full row rank
  const Eigen::MatrixXd K = Kkt(H, J);
  Factorization f(ToTriplets(K));
  ASSERT_EQ(f.info_ad[0], 0);
  ASSERT_EQ(f.info_bd[0], 0);
  EXPECT_EQ(f.info_bd[14], 2);  // H positive definite on the null space of J: inertia (3, 2, 0)
  const Eigen::VectorXd x_true = (Eigen::VectorXd(5) << 1, -2, 0.5, 3, -1).finished();
  const Eigen::VectorXd b = K * x_true;
  const Eigen::VectorXd x = f.Solve(b);
  EXPECT_LT(BackwardError(K, x, b), 4 * std::numeric_limits<double>::epsilon());
  EXPECT_LT((x - x_true).norm() / x_true.norm(), 1e-13);
}

TEST(DenseKktSolver, InertiaMatchesTheEigenvaluesOfRandomSymmetricMatrices) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  int two_by_two_pivots = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 2 + trial % 15;
    Eigen::MatrixXd M(n, n);
    for (int j = 0; j < n; ++j)
      for (int i = j; i < n; ++i) M(i, j) = M(j, i) = g(rng);
    for (int i = 0; i < n; i += 2) M(i, i) = 0.0;  // zero diagonals force 2x2 pivots
    const Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues();
    Factorization f(ToTriplets(M));
    ASSERT_EQ(f.info_bd[0], 0) << "trial " << trial;
    EXPECT_EQ(f.info_bd[14], (lambda.array() < 0.0).count()) << "trial " << trial;
    for (int k = 0; k < n; ++k) two_by_two_pivots += f.iw[3 + k] < 0;  // IW = [header(3), pivots]
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
    const double cond = lambda.cwiseAbs().maxCoeff() / lambda.cwiseAbs().minCoeff();
    EXPECT_LT(BackwardError(M, f.Solve(b), b), 1e3 * std::numeric_limits<double>::epsilon())
        << "trial " << trial << ", condition " << cond;
  }
  EXPECT_GT(two_by_two_pivots, 0);  // the 2x2 branch of the inertia count was exercised
}

TEST(DenseKktSolver, BadlyScaledKktSystemsKeepASmallComponentwiseBackwardError) {
  // 200 random KKT systems with rows and columns scaled by 1e-8 .. 1e8. Measured: worst
  // 4.4e-15 with the equilibration, 9e-13 without it.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> exponent(-8.0, 8.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + trial % 6, m = 1 + trial % 3;
    const Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return g(rng); });
    const Eigen::MatrixXd H = A * A.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd J = Eigen::MatrixXd::NullaryExpr(m, n, [&] { return g(rng); });
    const Eigen::VectorXd d = Eigen::VectorXd::NullaryExpr(n + m, [&] { return std::pow(10.0, exponent(rng)); });
    const Eigen::MatrixXd K = d.asDiagonal() * Kkt(H, J) * d.asDiagonal();
    Factorization f(ToTriplets(K));
    ASSERT_EQ(f.info_bd[0], 0) << "trial " << trial;
    EXPECT_EQ(f.info_bd[14], m) << "trial " << trial;
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n + m, [&] { return g(rng); });
    const Eigen::VectorXd x = f.Solve(b);
    const Eigen::VectorXd r = K * x - b;
    for (int i = 0; i < n + m; ++i)
      EXPECT_LT(std::abs(r(i)), 5e-14 * (K.row(i).cwiseAbs().dot(x.cwiseAbs()) + std::abs(b(i))))
          << "trial " << trial << ", row " << i;
  }
}

TEST(DenseKktSolver, FactorizingAgainWithoutNewValuesGivesTheSameSolution) {
  // Ipopt may call MA27BD again on the same A (after raising the pivot tolerance): the values
  // in A[0, NZ) must survive the factorization.
  Eigen::MatrixXd H(2, 2), J(1, 2);
  H << 2, 1, 1, 3;
  J << 1, -1;
  const Eigen::MatrixXd K = Kkt(H, J);
  const Triplets t = ToTriplets(K);
  Factorization f(t);
  ASSERT_EQ(f.info_bd[0], 0);
  const Eigen::VectorXd b = (Eigen::VectorXd(3) << 1, 2, 3).finished();
  const Eigen::VectorXd first = f.Solve(b);
  int n = f.n, nz = static_cast<int>(t.values.size()), la = static_cast<int>(f.a.size()),
      liw = static_cast<int>(f.iw.size()), nsteps = 1, maxfrt = 0, icntl[30], info[20];
  double cntl[5];
  DenseMa27Id(icntl, cntl);
  std::vector<int> ikeep(3 * n), iw1(2 * n);
  DenseMa27Bd(&n, &nz, t.rows.data(), t.cols.data(), f.a.data(), &la, f.iw.data(), &liw, ikeep.data(), &nsteps,
              &maxfrt, iw1.data(), icntl, cntl, info);
  ASSERT_EQ(info[0], 0);
  EXPECT_EQ(f.Solve(b), first);
  EXPECT_LT(BackwardError(K, first, b), 4 * std::numeric_limits<double>::epsilon());
}

TEST(DenseKktSolver, AnExactlySingularMatrixIsReportedRankDeficientAsMa27Does) {
  Eigen::MatrixXd M(3, 3);
  M << 1, 1, 0, 1, 1, 0, 0, 0, -2;  // eigenvalues 2, 0, -2
  Factorization f(ToTriplets(M));
  EXPECT_EQ(f.info_bd[0], 3);
  EXPECT_EQ(f.info_bd[1], 2);   // rank
  EXPECT_EQ(f.info_bd[14], 1);  // the zero eigenvalue is not counted negative
}

TEST(DenseKktSolver, WorkspaceAndIndexErrorsUseMa27sCodes) {
  Triplets t = ToTriplets(Eigen::MatrixXd::Identity(3, 3));
  int icntl[30], n = 3, nz = static_cast<int>(t.values.size()), nsteps = 0, iflag = 0, info[20];
  double cntl[5], ops = 0.0;
  DenseMa27Id(icntl, cntl);
  std::vector<int> iw(64), ikeep(9), iw1(6);
  int liw = static_cast<int>(iw.size());
  DenseMa27Ad(&n, &nz, t.rows.data(), t.cols.data(), iw.data(), &liw, ikeep.data(), iw1.data(), &nsteps, &iflag,
              icntl, cntl, info, &ops);
  ASSERT_EQ(info[0], 0);
  const int needed = info[4];
  std::vector<double> a(needed - 1, 0.0);
  int la = needed - 1, maxfrt = 0;
  std::copy(t.values.begin(), t.values.end(), a.begin());
  DenseMa27Bd(&n, &nz, t.rows.data(), t.cols.data(), a.data(), &la, iw.data(), &liw, ikeep.data(), &nsteps,
              &maxfrt, iw1.data(), icntl, cntl, info);
  EXPECT_EQ(info[0], -4);  // LA too small, the size needed in INFO(2)
  EXPECT_EQ(info[1], needed);

  int liw_small = 3 + n - 1;
  DenseMa27Bd(&n, &nz, t.rows.data(), t.cols.data(), a.data(), &la, iw.data(), &liw_small, ikeep.data(), &nsteps,
              &maxfrt, iw1.data(), icntl, cntl, info);
  EXPECT_EQ(info[0], -3);  // LIW too small
  EXPECT_EQ(info[1], 3 + n);

  t.rows[1] = 4;  // out of range
  DenseMa27Ad(&n, &nz, t.rows.data(), t.cols.data(), iw.data(), &liw, ikeep.data(), iw1.data(), &nsteps, &iflag,
              icntl, cntl, info, &ops);
  EXPECT_EQ(info[0], 1);
}

// Both kinds of program: a square system (zero Hessian) and an over-actuated trim with an
// objective (differenced Hessian). Ipopt with its own MUMPS is the reference.
TEST(DenseKktSolver, IpoptTrimsWithItAndAgreesWithMumps) {
  const AircraftModel m = LoadAircraftModel(galata::testing::SourcePath("models/nt33a/nt33a-fc1.yaml"));
  for (const std::string name : {"turn_bank_30deg", "minimum_effort_free_sideslip"}) {
    const auto cases = TrimCatalogue(m);
    const auto c = std::find_if(cases.begin(), cases.end(), [&](const TrimCase& t) { return t.name == name; });
    ASSERT_NE(c, cases.end()) << name;
    const TrimResult dense = Trim(m, c->problem, SolverId::kIpopt);
    SolverOptions with_mumps;
    with_mumps.ipopt_options = {{"linear_solver", "mumps"}};
    const TrimResult mumps = Trim(m, c->problem, SolverId::kIpopt, with_mumps);
    ASSERT_TRUE(dense.ok()) << name << ": " << dense.solve.message;
    ASSERT_TRUE(mumps.ok()) << name << ": " << mumps.solve.message;
    EXPECT_NE(dense.solve.method.find("Bunch-Kaufman"), std::string::npos) << dense.solve.method;
    EXPECT_NE(mumps.solve.method.find("mumps"), std::string::npos) << mumps.solve.method;
    const Eigen::VectorXd& a = *dense.solve.solution;
    const Eigen::VectorXd& b = *mumps.solve.solution;
    for (int i = 0; i < a.size(); ++i) EXPECT_NEAR(a(i), b(i), 1e-6 * std::max(1.0, std::abs(b(i)))) << name << " " << i;
  }
}

}  // namespace
}  // namespace galata

// The seeded generator of issue 17's large CAREs against the properties it promises: the
// modal structure it is built from, stabilisability and detectability by the PBH test in the
// caller's coordinates (an independent SVD), and reproducibility.
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <gtest/gtest.h>

#include "galata/riccati_collections/weakly_controllable.hpp"

namespace galata::riccati {
namespace {

using Eigen::MatrixXd;

double SmallestSingularValue(const MatrixXd& M) {
  return Eigen::JacobiSVD<MatrixXd>(M).singularValues().minCoeff();
}

TEST(WeaklyControllableCare, IsBuiltFromItsModalForm) {
  WeaklyControllableOptions o;
  o.states = 60;
  const WeaklyControllableCare g = MakeWeaklyControllableCare(o);
  const int n = o.states;
  EXPECT_LE((g.V.transpose() * g.V - MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(g.stable_abscissa, -0.5, 1e-12);
  const MatrixXd Az = g.V.transpose() * g.A * g.V;
  const int ns = n - o.unstable_modes;
  // Block diagonal: the unstable modes decouple, with lambda_i on the diagonal.
  EXPECT_LE(Az.topRightCorner(ns, o.unstable_modes).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LE(Az.bottomLeftCorner(o.unstable_modes, ns).cwiseAbs().maxCoeff(), 1e-13);
  for (int i = 0; i < o.unstable_modes; ++i)
    EXPECT_NEAR(Az(ns + i, ns + i), g.unstable_eigenvalues[i], 1e-13);
  // The unstable modes' rows of B_z are epsilon times a normal sample.
  const MatrixXd Bz = g.V.transpose() * g.B;
  for (int i = 0; i < o.unstable_modes; ++i) {
    // V'(V B_z) recovers the row to rounding of the largest entries of B (about one).
    EXPECT_NEAR(Bz.row(ns + i).norm(), g.input_row_norms[i], 1e-13);
    EXPECT_GT(g.input_row_norms[i], 0.1 * o.weak_gain);
    EXPECT_LT(g.input_row_norms[i], 10.0 * o.weak_gain);
  }
  EXPECT_TRUE(g.Q.isApprox(g.C.transpose() * g.C, 1e-15));
  EXPECT_EQ(g.R, MatrixXd::Identity(o.inputs, o.inputs));
}

TEST(WeaklyControllableCare, IsStabilisableAndDetectableByThePbhTest) {
  // PBH at every mode on or beyond the axis, in the caller's coordinates: sigma_min of
  // [A - lambda I, B] is about the row norm epsilon |b_i| (weak, far above rounding), of
  // [A - lambda I; C] about the column norm of C_z (order one).
  WeaklyControllableOptions o;
  o.states = 60;
  const WeaklyControllableCare g = MakeWeaklyControllableCare(o);
  const int n = o.states;
  const double rounding = 1e3 * n * std::numeric_limits<double>::epsilon() * g.A.norm();
  const Eigen::VectorXcd ev = Eigen::EigenSolver<MatrixXd>(g.A, false).eigenvalues();
  int unstable = 0;
  for (Eigen::Index k = 0; k < ev.size(); ++k) {
    if (ev(k).real() < 0.0) continue;
    ++unstable;
    EXPECT_NEAR(ev(k).imag(), 0.0, 1e-12);
    const double lambda = ev(k).real();
    MatrixXd controllability(n, n + o.inputs), observability(n + o.outputs, n);
    controllability << g.A - lambda * MatrixXd::Identity(n, n), g.B;
    observability << g.A - lambda * MatrixXd::Identity(n, n), g.C;
    const double s_c = SmallestSingularValue(controllability);
    const double s_o = SmallestSingularValue(observability);
    EXPECT_GT(s_c, 1e3 * rounding) << "lambda " << lambda;
    EXPECT_LT(s_c, 10.0 * o.weak_gain * std::sqrt(o.inputs)) << "lambda " << lambda;
    EXPECT_GT(s_o, 1e-3) << "lambda " << lambda;
  }
  EXPECT_EQ(unstable, o.unstable_modes);
}

TEST(WeaklyControllableCare, SameSeedGivesTheSameBitsAndAnotherSeedAnotherProblem) {
  WeaklyControllableOptions o;
  o.states = 20;
  const WeaklyControllableCare a = MakeWeaklyControllableCare(o), b = MakeWeaklyControllableCare(o);
  ASSERT_EQ(a.A.size(), b.A.size());
  EXPECT_EQ(std::memcmp(a.A.data(), b.A.data(), sizeof(double) * a.A.size()), 0);
  EXPECT_EQ(std::memcmp(a.B.data(), b.B.data(), sizeof(double) * a.B.size()), 0);
  o.seed += 1;
  EXPECT_GT((MakeWeaklyControllableCare(o).A - a.A).norm(), 1.0);
}

TEST(WeaklyControllableCare, RefusesSizesThatDoNotFit) {
  WeaklyControllableOptions o;
  o.states = 4;
  o.unstable_modes = 4;
  EXPECT_THROW(MakeWeaklyControllableCare(o), std::invalid_argument);
  o.unstable_modes = 2;
  o.weak_gain = 0.0;
  EXPECT_THROW(MakeWeaklyControllableCare(o), std::invalid_argument);
}

}  // namespace
}  // namespace galata::riccati

#include "galata/analyses/sparse_systems.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "galata/analyses/sparse_cases.hpp"
#include "galata/robustness/frequency_response.hpp"
#include "galata/sparse_lu/sparse_lu.hpp"

namespace galata {
namespace {

using robustness::AnalysisStatus;

double RelativeDifference(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) { return (a - b).norm() / b.norm(); }

// sigma_max of a real symmetric 2x2 [[a, b], [b, c]] (positive definite): its larger eigenvalue.
double LargerEigenvalue(const Eigen::MatrixXd& g) {
  const double m = 0.5 * (g(0, 0) + g(1, 1)), d = 0.5 * (g(0, 0) - g(1, 1));
  return m + std::hypot(d, g(0, 1));
}

TEST(SparseLu, SolvesAndTransposeSolvesAgainstDenseLu) {
  // A 4x4 non-symmetric complex matrix with a structural zero on the diagonal (pivoting needed).
  Eigen::MatrixXcd m(4, 4);
  using C = std::complex<double>;
  m << C(0, 0), C(2, 1), C(0, 0), C(0, 0),  //
      C(1, -1), C(0, 3), C(0, 0), C(4, 0),   //
      C(0, 0), C(1, 0), C(5, 2), C(0, 0),    //
      C(0, 0), C(0, 0), C(1, 1), C(3, 0);
  std::vector<int> starts = {0}, rows;
  std::vector<C> values;
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i)
      if (m(i, j) != C(0, 0)) {
        rows.push_back(i);
        values.push_back(m(i, j));
      }
    starts.push_back(static_cast<int>(rows.size()));
  }
  const sparse_lu::Pattern pattern(4, starts, rows);
  const sparse_lu::Factorization f = pattern.Factor(values);
  ASSERT_TRUE(f.ok()) << f.message();
  Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Random(4, 2), x = rhs, y = rhs;
  f.Solve(x, false);
  f.Solve(y, true);
  EXPECT_LT((m * x - rhs).norm() / rhs.norm(), 1e-14);
  EXPECT_LT((m.transpose() * y - rhs).norm() / rhs.norm(), 1e-14);
  // A singular matrix: a column of zeros' worth of values.
  std::vector<C> singular = values;
  for (int k = starts[2]; k < starts[3]; ++k) singular[static_cast<std::size_t>(k)] = 0.0;
  EXPECT_FALSE(pattern.Factor(singular).ok());
  EXPECT_THROW(sparse_lu::Pattern(2, {0, 1, 2}, {1, 1, 0}), std::invalid_argument);
  EXPECT_THROW(sparse_lu::Pattern(2, {0, 2, 2}, {1, 0}), std::invalid_argument);  // unsorted
}

TEST(SparseFrequencyResponse, HeatEquationAgainstItsModalClosedForm) {
  const int n = 2000;
  const std::vector<int> sites = {400, 1500};
  const SparseStateSpace s = sparse_cases::HeatEquation(n, sites);
  const std::vector<double> w = {0.0, 1.0, 37.0, 1e3, 1e5, 1e7};
  const robustness::FrequencyResponseResult r = SparseFrequencyResponse(s, w);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.method, "sparse_lu/klu");
  EXPECT_TRUE(r.pole_hits.empty());
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Eigen::MatrixXcd exact = sparse_cases::HeatEquationResponse(n, sites, {0.0, w[k]});
    EXPECT_LT(RelativeDifference(r.response[k], exact), 1e-9) << "w = " << w[k];
  }
  // w = 0 against the Green's function of the discrete Laplacian.
  EXPECT_LT(RelativeDifference(r.response[0], sparse_cases::HeatEquationStaticGain(n, sites).cast<std::complex<double>>()), 1e-12);
}

// Every frequency is refactored with the one reference pivot order, so the split of the
// frequencies among workers cannot change a bit.
TEST(SparseFrequencyResponse, IsBitIdenticalWhateverTheNumberOfWorkers) {
  const SparseStateSpace chain = sparse_cases::SpringChain(60, 2.0, 300.0, 0.8);
  std::vector<double> w = robustness::LogSpace(0.01, 100.0, 37);
  const robustness::FrequencyResponseResult one = SparseFrequencyResponse(chain, w, 1);
  ASSERT_TRUE(one.ok());
  for (int threads : {2, 3, 0, 64}) {
    const robustness::FrequencyResponseResult r = SparseFrequencyResponse(chain, w, threads);
    ASSERT_EQ(r.response.size(), one.response.size());
    for (std::size_t k = 0; k < w.size(); ++k)
      EXPECT_TRUE((r.response[k].array() == one.response[k].array()).all()) << threads << " " << k;
    const robustness::SigmaResponse a = SparseSingularValues(chain, w, 1), b = SparseSingularValues(chain, w, threads);
    for (std::size_t k = 0; k < w.size(); ++k)
      EXPECT_TRUE((a.singular_values[k].array() == b.singular_values[k].array()).all()) << threads << " " << k;
  }
  // A frequency that is not finite is refused before any worker starts, whatever the split.
  w[20] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SparseFrequencyResponse(chain, w, 2), std::invalid_argument);
  // And on the heat equation, from w = 0, with more frequencies than one worker's share.
  const SparseStateSpace heat = sparse_cases::HeatEquation(500, {100, 350});
  const std::vector<double> w2 = {0.0, 1.0, 2.0, 3.0, 4.0};
  const robustness::FrequencyResponseResult h1 = SparseFrequencyResponse(heat, w2, 1), h2 = SparseFrequencyResponse(heat, w2, 2);
  EXPECT_EQ(h1.pole_hits, h2.pole_hits);
  for (std::size_t k = 0; k < w2.size(); ++k) EXPECT_TRUE((h1.response[k].array() == h2.response[k].array()).all());
}

TEST(SparseFrequencyResponse, AgreesWithTheDenseRouteWithADescriptor) {
  const SparseStateSpace s = sparse_cases::SpringChain(40, 2.0, 300.0, 0.8);
  const StateSpace dense = ToDense(s);
  const std::vector<double> w = robustness::LogSpace(0.05, 200.0, 41);
  const auto sparse_r = SparseFrequencyResponse(s, w);
  // The dense route finds no pole near the axis either: the chain's eighty distinct, well
  // conditioned modes are not mistaken for a defective cluster by the eigenvalue error bounds.
  const auto dense_r = robustness::FrequencyResponse(dense, w);
  EXPECT_TRUE(sparse_r.pole_hits.empty());
  EXPECT_TRUE(dense_r.pole_hits.empty());
  for (std::size_t k = 0; k < w.size(); ++k)
    EXPECT_LT(RelativeDifference(sparse_r.response[k], dense_r.response[k]), 1e-9) << "w = " << w[k];
  // Springs in series: the static compliance of the free end is N / k.
  EXPECT_NEAR(sparse_r.response.size() > 0 ? std::abs(SparseFrequencyEvaluator(s).Evaluate(0.0).g(0, 0)) : 0.0, 40.0 / 300.0,
              1e-13);
}

TEST(SparseFrequencyResponse, PenzlFomAgainstItsClosedForm) {
  const SparseStateSpace s = sparse_cases::PenzlFom();
  ASSERT_EQ(s.num_states(), 1006);
  const SparseFrequencyEvaluator ev(s);
  for (double w : {0.0, 1.0, 99.5, 100.0, 200.0, 400.0, 1e4}) {
    const std::complex<double> exact = sparse_cases::PenzlFomResponse({0.0, w});
    EXPECT_LT(std::abs(ev.Evaluate(w).g(0, 0) - exact) / std::abs(exact), 1e-12) << "w = " << w;
  }
}

TEST(SparsePeak, HeatEquationNormIsTheStaticGainInClosedForm) {
  // n = 5000: beyond the exact certificate; C = B' and A symmetric negative definite make
  // sigma_max(G(0)) the norm.
  const int n = 5000;
  const std::vector<int> sites = {1000, 1200};
  const SparsePeakResult r = SparsePeak(sparse_cases::HeatEquation(n, sites));
  EXPECT_EQ(r.stability, SparseStability::kStableSymmetric);
  EXPECT_EQ(r.exact.status, AnalysisStatus::kNotRun);
  EXPECT_EQ(r.peak.bound, robustness::PeakBound::kLowerBound);
  EXPECT_EQ(r.peak.status, AnalysisStatus::kConverged);
  const double exact = LargerEigenvalue(sparse_cases::HeatEquationStaticGain(n, sites));
  EXPECT_NEAR(r.peak.value, exact, 1e-11 * exact);  // rounding in the LU of a matrix of condition 1e7
  EXPECT_EQ(r.peak.frequency_rad_s, 0.0);
  EXPECT_GT(r.grid_points, 100);
}

TEST(SparsePeak, DiscreteHeatEquationPeaksAtZFromItsContinuousGain) {
  const int n = 400;
  const double h = 1.0 / (n + 1.0), ts = 0.2 * h * h;  // eigenvalues of I + Ts A within (0, 1)
  const std::vector<int> sites = {100, 300};
  SparsePeakOptions o;
  o.exact_max_states = 0;
  const SparsePeakResult r = SparsePeak(sparse_cases::HeatEquation(n, sites, ts), o);
  // G(z = 1) = C (-Ts A)^-1 B = G_c(0) / Ts, the peak of a symmetric map with positive spectrum.
  const double exact = LargerEigenvalue(sparse_cases::HeatEquationStaticGain(n, sites)) / ts;
  EXPECT_NEAR(r.peak.value, exact, 1e-11 * exact);
  EXPECT_EQ(r.stability, SparseStability::kNotChecked);  // discrete: not checked by this rule
}

TEST(SparsePeak, ChainLowerBoundMeetsTheDenseCertificate) {
  // n = 200 states: the exact Hamiltonian route certifies it; the sparse lower bound alone must
  // come within the local search's tolerance of the same value, never above it.
  const SparseStateSpace s = sparse_cases::SpringChain(100, 1.0, 100.0, 20.0);
  const SparsePeakResult r = SparsePeak(s);
  ASSERT_EQ(r.exact.status, AnalysisStatus::kConverged) << r.exact.message;
  EXPECT_TRUE(r.peak.is_exact());
  EXPECT_LE(r.refined.value, r.exact.upper_bound * (1.0 + 1e-12));
  EXPECT_NEAR(r.refined.value, r.exact.norm, 1e-6 * r.exact.norm);
  EXPECT_EQ(r.stability, SparseStability::kNotChecked);
}

TEST(SparsePeak, APoleOnTheAxisIsReportedNotAveraged) {
  SparseStateSpace s = sparse_cases::HeatEquation(300, {10});
  // Insulated ends (Neumann): every row sums to zero, the uniform temperature is a mode at s = 0.
  s.A.coeffRef(0, 0) = -1.0 * (301.0 * 301.0);
  s.A.coeffRef(299, 299) = -1.0 * (301.0 * 301.0);
  const SparsePeakResult r = SparsePeak(s);
  EXPECT_EQ(r.peak.status, AnalysisStatus::kUnstable);
  ASSERT_FALSE(r.pole_hits.empty());
  EXPECT_EQ(r.pole_hits.front(), 0);  // at w = 0
  EXPECT_TRUE(std::isinf(r.peak.value));
}

TEST(ChooseRoute, SizeAndFillDecide) {
  EXPECT_EQ(ChooseRoute(sparse_cases::HeatEquation(1000, {1}), SystemRoute::kAuto).route, SystemRoute::kSparse);
  EXPECT_EQ(ChooseRoute(sparse_cases::HeatEquation(40, {1}), SystemRoute::kAuto).route, SystemRoute::kDense);
  SparseStateSpace dense_fill = ToSparse(ToDense(sparse_cases::HeatEquation(200, {1})));
  dense_fill.A = Eigen::MatrixXd::Constant(200, 200, -1e-3).sparseView(0.0, 0.0);
  EXPECT_EQ(ChooseRoute(dense_fill, SystemRoute::kAuto).route, SystemRoute::kDense);
  const RouteChoice forced = ChooseRoute(sparse_cases::HeatEquation(40, {1}), SystemRoute::kSparse);
  EXPECT_EQ(forced.route, SystemRoute::kSparse);
  EXPECT_FALSE(forced.automatic);
}

TEST(ToDense, RefusesASingularDescriptor) {
  SparseStateSpace s = sparse_cases::SpringChain(3, 1.0, 1.0, 0.1);
  s.E.coeffRef(4, 4) = 0.0;
  EXPECT_THROW(ToDense(s), std::invalid_argument);
}

}  // namespace
}  // namespace galata

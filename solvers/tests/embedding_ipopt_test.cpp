// What galata's dense KKT solver does to an embedding program's own use of Ipopt (ADR 0009):
// once galata has registered it, a program that asks its own Ipopt for ma27 gets galata's dense
// solver, and a program that keeps Ipopt's default gets MUMPS, untouched.
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <gtest/gtest.h>

#include "galata/analyses/trim.hpp"
#include "galata/models/model_file.hpp"
#include "galata/testing/matrix_compare.hpp"
#include "ipopt/dense_kkt_solver.hpp"

namespace galata {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// min (x0 - 1)^2 + (x1 - 2)^2 subject to x0 + x1 = 1: x = (0, 1).
class ProgramOfItsOwn final : public Ipopt::TNLP {
 public:
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = 2, m = 1, nnz_jac = 2, nnz_h = 2, style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    xl[0] = xl[1] = -1e19;
    xu[0] = xu[1] = 1e19;
    gl[0] = gu[0] = 1.0;
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    x[0] = x[1] = 0.0;
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = (x[0] - 1) * (x[0] - 1) + (x[1] - 2) * (x[1] - 2);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    g[0] = 2 * (x[0] - 1), g[1] = 2 * (x[1] - 2);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    g[0] = x[0] + x[1];
    return true;
  }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* r, Index* c, Number* v) override {
    if (v == nullptr) {
      r[0] = r[1] = 0, c[0] = 0, c[1] = 1;
    } else {
      v[0] = v[1] = 1.0;
    }
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number sigma, Index, const Number*, bool, Index, Index* r, Index* c,
              Number* v) override {
    if (v == nullptr) {
      r[0] = 0, c[0] = 0, r[1] = 1, c[1] = 1;
    } else {
      v[0] = v[1] = 2 * sigma;
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x_[0] = x[0], x_[1] = x[1];
  }
  double x_[2] = {0, 0};
};

// Runs the program's own Ipopt; returns the dense factorizations it caused.
long long RunOwnIpopt(const char* linear_solver, Ipopt::ApplicationReturnStatus& status, double x[2]) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  if (linear_solver) app->Options()->SetStringValue("linear_solver", linear_solver);
  Ipopt::SmartPtr<ProgramOfItsOwn> nlp = new ProgramOfItsOwn;
  const long long before = ipopt_detail::DenseKktFactorizations();
  status = app->Initialize("");
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  x[0] = nlp->x_[0], x[1] = nlp->x_[1];
  return ipopt_detail::DenseKktFactorizations() - before;
}

TEST(EmbeddingIpopt, AfterGalataTrimsTheProgramsOwnIpoptKeepsMumpsAndGetsTheDenseSolverOnlyForMa27) {
  // galata trims first: that registers its dense solver with Ipopt's loader, process-wide.
  const AircraftModel m = LoadAircraftModel(galata::testing::SourcePath("models/nt33a/nt33a-fc1.yaml"));
  const long long before_trim = ipopt_detail::DenseKktFactorizations();
  ASSERT_TRUE(Trim(m, TrimProblem::Make(m, Manoeuvre::kStraight, 0.0, m.flight_condition.airspeed_m_s, 0.0), SolverId::kIpopt)
                  .ok());
  EXPECT_GT(ipopt_detail::DenseKktFactorizations(), before_trim);  // galata's trims use it

  Ipopt::ApplicationReturnStatus status;
  double x[2];
  // Ipopt's default linear solver: MUMPS, and none of galata's factorizations.
  EXPECT_EQ(RunOwnIpopt(nullptr, status, x), 0);
  EXPECT_EQ(status, Ipopt::Solve_Succeeded);
  EXPECT_NEAR(x[0], 0.0, 1e-8);
  EXPECT_NEAR(x[1], 1.0, 1e-8);
  EXPECT_EQ(RunOwnIpopt("mumps", status, x), 0);
  EXPECT_EQ(status, Ipopt::Solve_Succeeded);
  // Asking for ma27 (HSL's, not in Debian) gets galata's dense solver instead.
  EXPECT_GT(RunOwnIpopt("ma27", status, x), 0);
  EXPECT_EQ(status, Ipopt::Solve_Succeeded);
  EXPECT_NEAR(x[0], 0.0, 1e-8);
  EXPECT_NEAR(x[1], 1.0, 1e-8);
}

}  // namespace
}  // namespace galata

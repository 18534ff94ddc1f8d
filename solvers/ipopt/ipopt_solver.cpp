#include "ipopt_solver.hpp"

#include <cmath>
#include <type_traits>
#include <variant>
#include <vector>
#include <exception>
#include <mutex>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "dense_kkt_solver.hpp"
#include "lagrangian_hessian.hpp"
#include "galata/core/format.hpp"
#include "galata/core/jacobian.hpp"

namespace galata {

const char* IpoptStatusName(int s) {
  switch (static_cast<Ipopt::ApplicationReturnStatus>(s)) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "unknown";
}

SolveStatus FromIpoptStatus(int s) {
  switch (static_cast<Ipopt::ApplicationReturnStatus>(s)) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Feasible_Point_Found:
      return SolveStatus::kConverged;
    case Ipopt::Solved_To_Acceptable_Level:  // Ipopt's own tolerances were NOT met
    case Ipopt::Search_Direction_Becomes_Too_Small:
    case Ipopt::User_Requested_Stop:
    case Ipopt::Restoration_Failed:
      return SolveStatus::kStalled;
    case Ipopt::Infeasible_Problem_Detected:
      return SolveStatus::kInfeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolveStatus::kMaxIterations;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Invalid_Option:
      return SolveStatus::kInvalidProblem;
    case Ipopt::Diverging_Iterates:
    case Ipopt::Error_In_Step_Computation:
    case Ipopt::Invalid_Number_Detected:
    case Ipopt::Unrecoverable_Exception:
    case Ipopt::NonIpopt_Exception_Thrown:
    case Ipopt::Insufficient_Memory:
    case Ipopt::Internal_Error:
      return SolveStatus::kNumericalFailure;
  }
  return SolveStatus::kNumericalFailure;
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr double kIpoptInfinity = 1e20;
constexpr int kMaxDifferencedHessian = 60;

// Every Ipopt solve in the process holds this lock. The sequential MUMPS behind Ipopt 3.11.9
// keeps Fortran module data, Ipopt's MUMPS interface an unguarded static instance count and its
// HSL loader global function pointers; a native linear_solver option or a KKT matrix beyond
// kDenseKktMaxOrder reaches them. The dense path is serialised too: that rests on no audit of
// every path through Ipopt (docs/adr/0006-thread-safety.md).
std::mutex& IpoptProcessLock() {
  static std::mutex lock;
  return lock;
}

// A thread's IpoptApplication. It keeps the last solve's objects, a MUMPS instance among them,
// until it is destroyed at the thread's exit, which is therefore done under the lock too.
struct ThreadApplication {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  ~ThreadApplication() {
    const std::lock_guard<std::mutex> serialised(IpoptProcessLock());
    app = nullptr;
  }
};

class ProgramNlp final : public Ipopt::TNLP {
 public:
  ProgramNlp(const Program& p, bool hessian, bool exact_jacobian)
      : p_(p), hessian_(hessian), exact_jacobian_(exact_jacobian), x_final_(p.Start()) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = p_.num_variables();
    m = p_.num_equations();
    nnz_jac_g = n * m;
    nnz_h_lag = hessian_ ? n * (n + 1) / 2 : 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = std::isfinite(p_.variables[i].lower) ? p_.variables[i].lower : -kIpoptInfinity;
      x_u[i] = std::isfinite(p_.variables[i].upper) ? p_.variables[i].upper : kIpoptInfinity;
    }
    for (Index j = 0; j < m; ++j) g_l[j] = g_u[j] = 0.0;
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = p_.variables[i].start;
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    if (!p_.objective) {
      f = 0.0;
      return true;
    }
    return Guard([&] { ++evaluations_; return p_.objective->Evaluate(x, &f) && std::isfinite(f); }, n);
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    if (!p_.objective) {
      for (Index i = 0; i < n; ++i) grad[i] = 0.0;
      return true;
    }
    return Guard([&] {
      if (exact_jacobian_) {
        double f = 0.0;
        ++evaluations_;
        return p_.objective->EvaluateWithJacobian(x, &f, grad) && AllFinite(grad, n);
      }
      const NumericalJacobian j = Differentiate(*p_.objective, x, n);
      if (!j.ok) return false;
      for (Index i = 0; i < n; ++i) grad[i] = j.jacobian(0, i);
      return true;
    }, n);
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    return Guard([&] {
      ++evaluations_;
      if (m == 0) return true;
      if (!p_.equations->Evaluate(x, g)) return false;
      for (Index j = 0; j < m; ++j)
        if (!std::isfinite(g[j])) return false;
      return true;
    }, n);
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      for (Index j = 0, k = 0; j < m; ++j)
        for (Index i = 0; i < n; ++i, ++k) {
          rows[k] = j;
          cols[k] = i;
        }
      return true;
    }
    return Guard([&] {
      if (exact_jacobian_) {
        std::vector<double> g(static_cast<std::size_t>(m));
        ++evaluations_;
        return p_.equations->EvaluateWithJacobian(x, g.data(), values) && AllFinite(values, n * m);
      }
      const NumericalJacobian jac = Differentiate(*p_.equations, x, n);
      if (!jac.ok) return false;
      for (Index j = 0, k = 0; j < m; ++j)
        for (Index i = 0; i < n; ++i, ++k) values[k] = jac.jacobian(j, i);
      return true;
    }, n);
  }
  // The Lagrangian Hessian's lower triangle by differences (lagrangian_hessian.hpp). Without
  // `hessian_` (a program with no objective, or Ipopt's quasi-Newton chosen) there is no
  // structure and nothing to compute.
  bool eval_h(Index n, const Number* x, bool, Number sigma, Index, const Number* y, bool, Index,
              Index* rows, Index* cols, Number* values) override {
    if (!hessian_) return true;
    if (values == nullptr) {
      for (Index i = 0, k = 0; i < n; ++i)
        for (Index j = 0; j <= i; ++j, ++k) {
          rows[k] = i;
          cols[k] = j;
        }
      return true;
    }
    return Guard([&] { return ipopt_detail::DifferencedLagrangianHessian(p_, x, sigma, y, values, evaluations_); }, n);
  }
  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n, Number* x_scaling,
                              bool& use_g_scaling, Index, Number*) override {
    obj_scaling = 1.0;
    use_x_scaling = true;
    for (Index i = 0; i < n; ++i) x_scaling[i] = 1.0 / p_.variables[i].scale;
    use_g_scaling = false;
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x_final_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

  const Eigen::VectorXd& x_final() const { return x_final_; }
  int evaluations() const { return evaluations_; }
  const std::string& callback_error() const { return callback_error_; }

 private:
  static bool AllFinite(const Number* v, Index count) {
    for (Index i = 0; i < count; ++i)
      if (!std::isfinite(v[i])) return false;
    return true;
  }
  // Exceptions must never cross Ipopt's callbacks: report failure instead.
  template <typename F>
  bool Guard(F&& f, Index) {
    try {
      return f();
    } catch (const std::exception& e) {
      callback_error_ = e.what();
      return false;
    }
  }
  NumericalJacobian Differentiate(const ProgramFunction& f, const Number* x, Index n) {
    const Eigen::VectorXd at = Eigen::Map<const Eigen::VectorXd>(x, n);
    const VectorFunction g = [&f](const Eigen::VectorXd& z, Eigen::VectorXd& y) {
      y.resize(f.num_outputs());
      return f.Evaluate(z.data(), y.data()) && y.allFinite();
    };
    CentralDifferenceOptions o;
    o.relative_step = 1e-4;
    NumericalJacobian j = CentralDifferenceJacobian(g, at, o);
    evaluations_ += j.evaluations;
    return j;
  }

  const Program& p_;
  const bool hessian_;
  const bool exact_jacobian_;  // the program's own Jacobian (dual numbers) instead of differences
  Eigen::VectorXd x_final_;
  int evaluations_ = 0;
  std::string callback_error_;
};

class IpoptSolver final : public Solver {
 public:
  std::string name() const override { return "ipopt"; }
  std::string Unsupported(const Program& p) const override {
    if (p.num_equations() > p.num_variables())
      return "more equations (" + std::to_string(p.num_equations()) + ") than variables (" +
             std::to_string(p.num_variables()) + "): the equality constraints are over-determined";
    if (p.num_equations() < p.num_variables() && !p.objective)
      return "under-determined without an objective: choose an objective (e.g. minimum control effort)";
    return {};
  }
  SolveResult Run(const Program& p, const SolverOptions& options) const override {
    const std::lock_guard<std::mutex> serialised(IpoptProcessLock());
    // Creating an IpoptApplication registers every option Ipopt has and costs milliseconds;
    // one per thread is reused, with every option this adaptor relies on set on each call.
    thread_local ThreadApplication thread_application;
    const Ipopt::SmartPtr<Ipopt::IpoptApplication>& app = thread_application.app;
    app->Options()->clear();
    auto& o = *app->Options();
    o.SetIntegerValue("print_level", 0);
    o.SetStringValue("sb", "yes");
    // Without an objective the program is a square system of equations (Unsupported refuses
    // the rest) whose multipliers vanish at a solution with a non-singular Jacobian: there the
    // Lagrangian Hessian sum_j y_j d2c_j is zero, and taking it as zero makes each step a
    // Newton step on the equations (plus the barrier terms Ipopt adds for the bounds). With an
    // objective the Hessian matters: by differences up to kMaxDifferencedHessian variables
    // (2 n^2 evaluations each), Ipopt's limited-memory quasi-Newton beyond.
    o.SetStringValue("hessian_approximation",
                     !p.objective || p.num_variables() <= kMaxDifferencedHessian ? "exact" : "limited-memory");
    o.SetIntegerValue("max_iter", options.max_iterations);
    o.SetNumericValue("max_cpu_time", options.max_wall_time_s);
    o.SetNumericValue("tol", 1e-10);
    o.SetNumericValue("constr_viol_tol", 0.1 * p.tolerance);
    o.SetNumericValue("bound_relax_factor", 0.0);  // bounds are hard limits (control travel)
    o.SetStringValue("nlp_scaling_method", "user-scaling");
    // The KKT matrix of a galata program is small and dense: factorize it densely (see
    // dense_kkt_solver.hpp), through Ipopt's MA27 interface, which in galata always means
    // that solver (HSL's MA27 is not in Debian). Larger programs keep MUMPS; a native
    // linear_solver option below overrides either choice.
    ipopt_detail::RegisterDenseKktSolverWithIpopt();
    if (p.num_variables() + p.num_equations() <= ipopt_detail::kDenseKktMaxOrder)
      o.SetStringValue("linear_solver", "ma27");
    SolveResult r;
    for (const IpoptOption& option : options.ipopt_options) {
      // Native pass-through with the type the caller declared (Ipopt's own option types).
      const bool ok = std::visit(
          [&](const auto& v) {
            using V = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<V, int>) return o.SetIntegerValue(option.name, v, true, true);
            else if constexpr (std::is_same_v<V, double>) return o.SetNumericValue(option.name, v, true, true);
            else return o.SetStringValue(option.name, v, true, true);
          },
          option.value);
      if (!ok) {
        r.status = SolveStatus::kInvalidProblem;
        r.native_status = "Invalid_Option";
        r.message = "Ipopt refused the option " + option.name + " = " +
                    std::visit([](const auto& v) {
                      if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::string>) return v;
                      else return FormatNumber(static_cast<double>(v));
                    }, option.value);
        r.last_iterate = p.Start();
        return r;
      }
    }
    // Decided after the pass-through, so that a native hessian_approximation is honoured.
    std::string hessian;
    o.GetStringValue("hessian_approximation", hessian, "");
    const bool differenced_hessian = p.objective && hessian == "exact";
    const bool exact_jacobian = options.ipopt_exact_jacobian && (!p.equations || p.equations->has_jacobian()) &&
                                (!p.objective || p.objective->has_jacobian());
    Ipopt::SmartPtr<ProgramNlp> nlp = new ProgramNlp(p, differenced_hessian, exact_jacobian);
    // An empty file name: never read an ipopt.opt from the working directory behind the
    // caller's back (results must not depend on where galata runs).
    Ipopt::ApplicationReturnStatus status = app->Initialize("");
    if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
    r.status = FromIpoptStatus(static_cast<int>(status));
    r.native_status = IpoptStatusName(static_cast<int>(status));
    if (Ipopt::IsValid(app->Statistics())) r.iterations = app->Statistics()->IterationCount();
    r.evaluations = nlp->evaluations();
    r.last_iterate = nlp->x_final();
    r.message = nlp->callback_error().empty() ? r.native_status : "callback failed: " + nlp->callback_error();
    std::string linear_solver;
    o.GetStringValue("linear_solver", linear_solver, "");
    const std::string hessian_method = hessian == "limited-memory" ? "limited-memory quasi-Newton"
                                       : differenced_hessian ? "by central differences of the Lagrangian"
                                                             : "zero (equations only)";
    const std::string kkt_method =
        linear_solver == "ma27" ? "dense Bunch-Kaufman LDL' (LAPACK DSYTRF), equilibrated" : linear_solver;
    r.method = std::string("Ipopt interior point; ") +
               (exact_jacobian ? "exact Jacobian (forward-mode dual numbers)" : "Richardson central-difference Jacobian") +
               "; Hessian " + hessian_method +
               "; KKT factorization " + kkt_method;
    return r;
  }
};

}  // namespace

std::unique_ptr<Solver> MakeIpoptSolver() { return std::make_unique<IpoptSolver>(); }

}  // namespace galata

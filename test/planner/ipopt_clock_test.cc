#include "planner/ipopt_clock.h"

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "planner/dense_kkt.h"

namespace spatula::planner {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// min (x - 1)^2 over one bounded variable, whose objective sleeps: it takes
// wall time but almost no CPU time.
class SleepyParabola : public Ipopt::TNLP {
 public:
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = 1;
    m = 0;
    nnz_jac = 0;
    nnz_h = 1;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number*, Number*) override {
    x_l[0] = -10;
    x_u[0] = 10;
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    x[0] = 5;
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    f = (x[0] - 1) * (x[0] - 1);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    g[0] = 2 * (x[0] - 1);
    return true;
  }
  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override { return true; }
  bool eval_h(Index, const Number*, bool, Number sigma, Index, const Number*, bool, Index, Index* rows, Index* cols,
              Number* values) override {
    if (values == nullptr) {
      rows[0] = 0;
      cols[0] = 0;
    } else {
      values[0] = 2 * sigma;
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    x_final = x[0];
  }
  double x_final = 0;
};

TEST(IpoptClockTest, IsInstalledWhereverTheDenseSolverIs) {
  // Both are built against Ipopt 3.11.9 alone.
  EXPECT_EQ(IpoptClockIsCheap(), DenseKktAvailable());
}

TEST(IpoptClockTest, IpoptsOwnTimersReadIt) {
  if (!IpoptClockIsCheap()) GTEST_SKIP() << "this build keeps Ipopt's getrusage timers (Ipopt is not 3.11.9)";
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  ASSERT_EQ(app->Initialize(), Ipopt::Solve_Succeeded);
  Ipopt::SmartPtr<SleepyParabola> nlp = new SleepyParabola;
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(app->OptimizeTNLP(nlp), Ipopt::Solve_Succeeded);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_NEAR(nlp->x_final, 1.0, 1e-6);
  // Ipopt's "CPU time" is this clock's, so it counts the objective's sleeps,
  // which getrusage's user time would not; its system time is nil.
  const double cpu_s = app->Statistics()->TotalCpuTime();
  EXPECT_GE(cpu_s, 0.005);
  EXPECT_LE(cpu_s, wall_s);
  EXPECT_EQ(app->Statistics()->TotalSysTime(), 0.0);
}

}  // namespace
}  // namespace spatula::planner

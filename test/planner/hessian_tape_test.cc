#include "planner/hessian_tape.h"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "planner/robot_model.h"
#include "planner/types.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "test/test_models.h"

namespace spatula::planner {
namespace {

using T2 = Taped<2>;

// Every kind of entry: sums and differences, products and quotients with
// constants, products and quotients of two recorded values, a square (one
// parent twice), a constant over a value, sin, cos, sqrt and atan2.
template <typename T>
T F(const T& x, const T& y) {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T c = T(2.0);
  return x * y + 3.0 * x - y / 2.0 + sin(x) * y - (c - x) / y + 0.5 * x * x + c * x + x / y + 1.5 / y +
         cos(y) * x + sqrt(x + y * y) + atan2(y, x) + y * y;
}

// Central differences of F's gradient (closed-form enough for a check of
// second derivatives at 1e-7).
void Reference(double x, double y, double g[2], double h[2][2]) {
  const double e = 1e-4;
  auto grad = [](double a, double b, double out[2]) {
    const double d = 1e-4;
    out[0] = (F(a + d, b) - F(a - d, b)) / (2 * d);
    out[1] = (F(a, b + d) - F(a, b - d)) / (2 * d);
  };
  grad(x, y, g);
  double gp[2], gm[2];
  grad(x + e, y, gp);
  grad(x - e, y, gm);
  for (int j = 0; j < 2; ++j) h[0][j] = (gp[j] - gm[j]) / (2 * e);
  grad(x, y + e, gp);
  grad(x, y - e, gm);
  for (int j = 0; j < 2; ++j) h[1][j] = (gp[j] - gm[j]) / (2 * e);
}

TEST(HessianTapeTest, TangentsAndTheReverseSweepGiveTheGradientAndHessian) {
  const double x0 = 0.7, y0 = 1.3;
  HessianTape<2> tape;
  ScopedHessianTape<2> scope(&tape);
  const T2 x = T2::Input(x0, 0);
  const T2 y = T2::Input(y0, 1);
  const T2 f = F(x, y);
  EXPECT_NEAR(f.v, F(x0, y0), 1e-14);
  double g[2], h[2][2];
  Reference(x0, y0, g, h);
  std::vector<double> tangent, adjoint, adjoint_tangent;
  std::vector<char> touched;
  tape.Forward(&tangent);
  EXPECT_NEAR(tangent[2 * f.id + 0], g[0], 1e-8);
  EXPECT_NEAR(tangent[2 * f.id + 1], g[1], 1e-8);
  const double lambda = -1.7;
  adjoint.assign(tape.size(), 0.0);
  adjoint[f.id] = lambda;
  tape.Reverse(tangent, &adjoint, &adjoint_tangent, &touched);
  // The same through the jet tape (reverse_ad.h), exact: the two agree to
  // round-off, and both with central differences.
  using Fwd = Jet1<2>;
  using R = Rev<Fwd>;
  Tape<Fwd> jet_tape;
  ScopedTape<Fwd> jet_scope(&jet_tape);
  const R jx = R::Input(Fwd::Variable(x0, 0));
  const R jy = R::Input(Fwd::Variable(y0, 1));
  const R jf = F(jx, jy);
  std::vector<Fwd> jet_adjoint(jet_tape.size(), Fwd(0.0));
  jet_adjoint[jf.id] = Fwd(lambda);
  jet_tape.Reverse(&jet_adjoint);
  for (int i = 0; i < 2; ++i) {
    const int id = i == 0 ? x.id : y.id;
    const Fwd& exact = jet_adjoint[i == 0 ? jx.id : jy.id];
    EXPECT_NEAR(adjoint[id], lambda * g[i], 1e-8) << i;
    EXPECT_NEAR(adjoint[id], exact.v, 1e-13) << i;
    ASSERT_TRUE(touched[id]);
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR(adjoint_tangent[2 * id + j], lambda * h[i][j], 1e-6) << i << ", " << j;
      EXPECT_NEAR(adjoint_tangent[2 * id + j], exact.g[j], 1e-12) << i << ", " << j;
    }
  }
}

TEST(HessianTapeTest, ConstantsZerosAndOnesRecordNothing) {
  HessianTape<2> tape;
  ScopedHessianTape<2> scope(&tape);
  const T2 c = T2(2.0) * T2(3.0) + 1.0;
  EXPECT_EQ(c.id, -1);
  EXPECT_EQ(tape.size(), 0);
  const T2 x = T2::Input(0.5, 0);
  const T2 y = T2::Input(-1.5, 1);
  const T2 zero = x * T2(0.0) + T2(0.0) * y + 0.0 * x;
  EXPECT_EQ(zero.id, -1);
  const T2 same = (T2(1.0) * x) * 1.0 + T2(0.0) - 0.0 + 0.0;
  EXPECT_EQ(same.id, x.id);
  EXPECT_EQ(tape.size(), 2);
}

// Records the robot's torques, site position, orientation and acceleration
// at x = (q, qd, qdd) on the active tape of scalar S; `in` gets the inputs'
// entries.
template <typename S, typename MakeInput>
std::vector<S> RecordRobotRows(const RobotModel& robot, const double* x, MakeInput make_input, std::vector<int>* in) {
  JointVec<S> q, qd, qdd;
  for (int j = 0; j < kNumJoints; ++j) {
    q[j] = make_input(x[j], j);
    qd[j] = make_input(x[6 + j], 6 + j);
    qdd[j] = make_input(x[12 + j], 12 + j);
    (*in)[j] = q[j].id;
    (*in)[6 + j] = qd[j].id;
    (*in)[12 + j] = qdd[j].id;
  }
  SiteMotion<S> site;
  const JointVec<S> tau = robot.InverseDynamicsAndSite<S>(q, qd, qdd, &site);
  std::vector<S> out;
  for (int j = 0; j < 6; ++j) out.push_back(tau[j]);
  for (int k = 0; k < 3; ++k) out.push_back(site.p_WS[k]);
  for (int k = 0; k < 9; ++k) out.push_back(site.R_WS(k % 3, k / 3));
  for (int k = 0; k < 3; ++k) out.push_back(site.a_WS[k]);
  return out;
}

// The robot's torques and site motion through both tapes: the tape of
// numbers against the jets carried through every operation (Rev<Jet1>),
// Jacobian rows and the Hessian of a weighted sum.
TEST(HessianTapeTest, RobotDynamicsAndSiteMatchTheJetTape) {
  std::string error;
  auto model = sim::LoadModelFromFile(test::KitchenModelPath(), &error);
  ASSERT_NE(model, nullptr) << error;
  auto robot = RobotModel::FromMjModel(model.get(), sim::kSpatulaSiteName, &error);
  ASSERT_TRUE(robot) << error;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  constexpr int kDirs = 3 * kNumJoints;
  for (int trial = 0; trial < 5; ++trial) {
    double x[kDirs];
    for (double& v : x) v = u(rng);
    std::vector<double> weights;
    for (int r = 0; r < 6 + 3 + 9 + 3; ++r) weights.push_back(u(rng));
    // Jet tape.
    Tape<NodeFwd> jet_tape;
    std::vector<int> jet_in(kDirs);
    std::vector<NodeRevJet> jet_out;
    {
      ScopedTape<NodeFwd> scope(&jet_tape);
      jet_out = RecordRobotRows<NodeRevJet>(
          *robot, x, [](double v, int d) { return NodeRevJet::Input(NodeFwd::Variable(v, d)); }, &jet_in);
    }
    std::vector<NodeFwd> jet_adjoint(jet_tape.size(), NodeFwd(0.0));
    for (size_t r = 0; r < jet_out.size(); ++r) {
      if (jet_out[r].id >= 0) jet_adjoint[jet_out[r].id] += NodeFwd(weights[r]);
    }
    jet_tape.Reverse(&jet_adjoint);
    // Tape of numbers.
    HessianTape<kDirs> tape;
    std::vector<int> in(kDirs);
    std::vector<NodeRev> out;
    {
      ScopedHessianTape<kDirs> scope(&tape);
      out = RecordRobotRows<NodeRev>(*robot, x, [](double v, int d) { return NodeRev::Input(v, d); }, &in);
    }
    std::vector<double> tangent, adjoint, adjoint_tangent;
    std::vector<char> touched;
    tape.Forward(&tangent);
    adjoint.assign(tape.size(), 0.0);
    for (size_t r = 0; r < out.size(); ++r) {
      if (out[r].id >= 0) adjoint[out[r].id] += weights[r];
    }
    tape.Reverse(tangent, &adjoint, &adjoint_tangent, &touched);
    double scale = 1;
    for (size_t r = 0; r < out.size(); ++r) {
      ASSERT_NEAR(out[r].v, jet_out[r].v.v, 1e-12 * (1 + std::abs(jet_out[r].v.v))) << r;
      for (int d = 0; d < kDirs; ++d) {
        const double want = jet_out[r].id < 0 ? 0.0 : jet_out[r].v.g[d];
        const double got = out[r].id < 0 ? 0.0 : tangent[static_cast<size_t>(out[r].id) * kDirs + d];
        EXPECT_NEAR(got, want, 1e-10 * (1 + std::abs(want))) << "row " << r << " dir " << d;
        scale = std::max(scale, std::abs(want));
      }
    }
    int checked = 0;
    for (int a = 0; a < kDirs; ++a) {
      EXPECT_NEAR(adjoint[in[a]], jet_adjoint[jet_in[a]].v, 1e-10 * scale) << a;
      for (int b = 0; b < kDirs; ++b) {
        const double want = jet_adjoint[jet_in[a]].g[b];
        EXPECT_NEAR(touched[in[a]] ? adjoint_tangent[static_cast<size_t>(in[a]) * kDirs + b] : 0.0, want, 1e-9 * (scale + std::abs(want)))
            << "Hessian (" << a << ", " << b << ")";
        if (want != 0) ++checked;
      }
    }
    EXPECT_GT(checked, kDirs * kDirs / 3) << "the Hessian is mostly nonzero; the test compares real numbers";
  }
}

}  // namespace
}  // namespace spatula::planner

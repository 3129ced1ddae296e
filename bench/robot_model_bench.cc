// Cost of the robot model's node functions, against MuJoCo's own
// mj_inverse on the same state as the in-run baseline.
#include <benchmark/benchmark.h>

#include <random>

#include "planner/robot_model.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"

namespace spatula::planner {
namespace {

struct Fixture {
  Fixture() {
    std::string error;
    model = sim::LoadModelFromFile(sim::kDefaultModelPath, &error);
    if (!model) throw std::runtime_error(error);
    model->opt.disableflags |= mjDSBL_CONSTRAINT;
    data = sim::MakeData(model.get());
    robot = *RobotModel::FromMjModel(model.get(), sim::kSpatulaSiteName, &error);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < kNumJoints; ++i) {
      q[i] = u(rng);
      qd[i] = 2 * u(rng);
      qdd[i] = 5 * u(rng);
    }
  }
  sim::ModelPtr model;
  sim::DataPtr data;
  RobotModel robot;
  JointVec<double> q, qd, qdd;
};

Fixture& Get() {
  static Fixture f;
  return f;
}

void BM_MjInverse(benchmark::State& state) {
  Fixture& f = Get();
  for (int i = 0; i < kNumJoints; ++i) {
    f.data->qpos[i] = f.q[i];
    f.data->qvel[i] = f.qd[i];
    f.data->qacc[i] = f.qdd[i];
  }
  for (auto _ : state) {
    mj_inverse(f.model.get(), f.data.get());
    benchmark::DoNotOptimize(f.data->qfrc_inverse[0]);
  }
}
BENCHMARK(BM_MjInverse);

void BM_InverseDynamicsDouble(benchmark::State& state) {
  Fixture& f = Get();
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.robot.InverseDynamics<double>(f.q, f.qd, f.qdd));
  }
}
BENCHMARK(BM_InverseDynamicsDouble);

void BM_InverseDynamicsAutoDiff18(benchmark::State& state) {
  Fixture& f = Get();
  JointVec<NodeAutoDiff> q, qd, qdd;
  for (int i = 0; i < kNumJoints; ++i) {
    q[i] = NodeAutoDiff(f.q[i], 18, i);
    qd[i] = NodeAutoDiff(f.qd[i], 18, 6 + i);
    qdd[i] = NodeAutoDiff(f.qdd[i], 18, 12 + i);
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.robot.InverseDynamics<NodeAutoDiff>(q, qd, qdd));
  }
}
BENCHMARK(BM_InverseDynamicsAutoDiff18);

void BM_SiteKinematicsDouble(benchmark::State& state) {
  Fixture& f = Get();
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.robot.SiteKinematics<double>(f.q, f.qd, f.qdd));
  }
}
BENCHMARK(BM_SiteKinematicsDouble);

void BM_SiteKinematicsAutoDiff18(benchmark::State& state) {
  Fixture& f = Get();
  JointVec<NodeAutoDiff> q, qd, qdd;
  for (int i = 0; i < kNumJoints; ++i) {
    q[i] = NodeAutoDiff(f.q[i], 18, i);
    qd[i] = NodeAutoDiff(f.qd[i], 18, 6 + i);
    qdd[i] = NodeAutoDiff(f.qdd[i], 18, 12 + i);
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(f.robot.SiteKinematics<NodeAutoDiff>(q, qd, qdd));
  }
}
BENCHMARK(BM_SiteKinematicsAutoDiff18);

}  // namespace
}  // namespace spatula::planner

namespace spatula::planner {
namespace {

template <typename F>
void WithNodeJets(F f) {
  Fixture& fx = Get();
  JointVec<NodeJet> q, qd, qdd;
  for (int i = 0; i < kNumJoints; ++i) {
    q[i] = NodeJet::Variable(fx.q[i], i);
    qd[i] = NodeJet::Variable(fx.qd[i], 6 + i);
    qdd[i] = NodeJet::Variable(fx.qdd[i], 12 + i);
  }
  f(fx, q, qd, qdd);
}

void BM_InverseDynamicsJet2(benchmark::State& state) {
  WithNodeJets([&](Fixture& fx, auto& q, auto& qd, auto& qdd) {
    for (auto _ : state) benchmark::DoNotOptimize(fx.robot.InverseDynamics<NodeJet>(q, qd, qdd));
  });
}
BENCHMARK(BM_InverseDynamicsJet2);

void BM_SiteKinematicsJet2(benchmark::State& state) {
  WithNodeJets([&](Fixture& fx, auto& q, auto& qd, auto& qdd) {
    for (auto _ : state) benchmark::DoNotOptimize(fx.robot.SiteKinematics<NodeJet>(q, qd, qdd));
  });
}
BENCHMARK(BM_SiteKinematicsJet2);

}  // namespace
}  // namespace spatula::planner

namespace spatula::planner {
namespace {

void BM_InverseDynamicsFwd18(benchmark::State& state) {
  Fixture& fx = Get();
  JointVec<NodeFwd> q, qd, qdd;
  for (int i = 0; i < kNumJoints; ++i) {
    q[i] = NodeFwd::Variable(fx.q[i], i);
    qd[i] = NodeFwd::Variable(fx.qd[i], 6 + i);
    qdd[i] = NodeFwd::Variable(fx.qdd[i], 12 + i);
  }
  for (auto _ : state) benchmark::DoNotOptimize(fx.robot.InverseDynamics<NodeFwd>(q, qd, qdd));
}
BENCHMARK(BM_InverseDynamicsFwd18);

// Exact Hessian of lambda^T u by forward-over-reverse: record, then sweep.
void BM_InverseDynamicsHessianTape(benchmark::State& state) {
  Fixture& fx = Get();
  Tape<NodeFwd> tape;
  std::vector<NodeFwd> adjoint;
  for (auto _ : state) {
    tape.Clear();
    ScopedTape<NodeFwd> scope(&tape);
    JointVec<NodeRevJet> q, qd, qdd;
    for (int i = 0; i < kNumJoints; ++i) {
      q[i] = NodeRevJet::Input(NodeFwd::Variable(fx.q[i], i));
      qd[i] = NodeRevJet::Input(NodeFwd::Variable(fx.qd[i], 6 + i));
      qdd[i] = NodeRevJet::Input(NodeFwd::Variable(fx.qdd[i], 12 + i));
    }
    const JointVec<NodeRevJet> u = fx.robot.InverseDynamics<NodeRevJet>(q, qd, qdd);
    adjoint.assign(tape.size(), NodeFwd(0.0));
    for (int i = 0; i < kNumJoints; ++i) adjoint[u[i].id] += NodeFwd(1.0 + i);
    tape.Reverse(&adjoint);
    benchmark::DoNotOptimize(adjoint[0].g[0]);
    state.counters["tape_entries"] = tape.size();
  }
}
BENCHMARK(BM_InverseDynamicsHessianTape);

// The same Hessian from the planner's tape of plain numbers: record, forward
// tangents, reverse sweep.
void BM_InverseDynamicsHessianTapeOfNumbers(benchmark::State& state) {
  Fixture& fx = Get();
  HessianTape<3 * kNumJoints> tape;
  std::vector<double> tangent, adjoint, adjoint_tangent;
  std::vector<char> touched;
  for (auto _ : state) {
    tape.Clear();
    ScopedHessianTape<3 * kNumJoints> scope(&tape);
    JointVec<NodeRev> q, qd, qdd;
    for (int i = 0; i < kNumJoints; ++i) {
      q[i] = NodeRev::Input(fx.q[i], i);
      qd[i] = NodeRev::Input(fx.qd[i], 6 + i);
      qdd[i] = NodeRev::Input(fx.qdd[i], 12 + i);
    }
    const JointVec<NodeRev> u = fx.robot.InverseDynamics<NodeRev>(q, qd, qdd);
    tape.Forward(&tangent);
    adjoint.assign(tape.size(), 0.0);
    for (int i = 0; i < kNumJoints; ++i) adjoint[u[i].id] += 1.0 + i;
    tape.Reverse(tangent, &adjoint, &adjoint_tangent, &touched);
    benchmark::DoNotOptimize(adjoint_tangent[0]);
    state.counters["tape_entries"] = tape.size();
  }
}
BENCHMARK(BM_InverseDynamicsHessianTapeOfNumbers);

}  // namespace
}  // namespace spatula::planner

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

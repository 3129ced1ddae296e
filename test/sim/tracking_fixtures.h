// Models and trajectories the tracking tests share.
#pragma once

#include <mujoco/mujoco.h>

#include "common/joints.h"
#include "common/node_trajectory.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"

namespace spatula::test {

/// Six independent hinges (one per body, no coupling, no gravity), each with
/// inertia 0.5 kg m^2 about its axis and 0.1 kg m^2 of armature, plus the
/// site and the free body the tracker reads.
inline constexpr const char* kSixHingesXml = R"(
<mujoco>
  <option timestep="0.001" gravity="0 0 0" integrator="Euler"/>
  <worldbody>
    <body name="b1"><joint name="j1" axis="0 0 1" armature="0.1"/><inertial pos="0 0 0" mass="1" diaginertia="0.5 0.5 0.5"/></body>
    <body name="b2"><joint name="j2" axis="0 0 1" armature="0.1"/><inertial pos="0 0 0" mass="1" diaginertia="0.5 0.5 0.5"/></body>
    <body name="b3"><joint name="j3" axis="0 0 1" armature="0.1"/><inertial pos="0 0 0" mass="1" diaginertia="0.5 0.5 0.5"/></body>
    <body name="b4"><joint name="j4" axis="0 0 1" armature="0.1"/><inertial pos="0 0 0" mass="1" diaginertia="0.5 0.5 0.5"/></body>
    <body name="b5"><joint name="j5" axis="0 0 1" armature="0.1"/><inertial pos="0 0 0" mass="1" diaginertia="0.5 0.5 0.5"/></body>
    <body name="b6"><joint name="j6" axis="0 0 1" armature="0.1"/><inertial pos="0 0 0" mass="1" diaginertia="0.5 0.5 0.5"/>
      <site name="tip" pos="0.2 0 0"/></body>
    <body name="puck" pos="0 0 1"><freejoint name="puck_free"/><geom type="sphere" size="0.05" contype="0" conaffinity="0"/></body>
  </worldbody>
  <actuator>
    <motor joint="j1"/><motor joint="j2"/><motor joint="j3"/><motor joint="j4"/><motor joint="j5"/><motor joint="j6"/>
  </actuator>
</mujoco>
)";

/// The layout of kSixHingesXml: hinge j is joint j and motor j.
inline sim::KitchenLayout SixHingesLayout(const mjModel* m) {
  sim::KitchenLayout layout;
  for (int j = 0; j < sim::kNumArmJoints; ++j) {
    layout.joint_id[j] = j;
    layout.qpos_adr[j] = m->jnt_qposadr[j];
    layout.dof_adr[j] = m->jnt_dofadr[j];
    layout.actuator_id[j] = j;
  }
  layout.site_id = mj_name2id(m, mjOBJ_SITE, "tip");
  layout.burger_body_id = mj_name2id(m, mjOBJ_BODY, "puck");
  layout.burger_joint_id = mj_name2id(m, mjOBJ_JOINT, "puck_free");
  return layout;
}

/// A minimum-jerk move of the arm joints by `delta` (rad, size 6) over `T_s`
/// from the state of `data`, sampled at `num_nodes` nodes, with MuJoCo's own
/// inverse dynamics (mj_inverse at each node) as the torques u.
inline NodeTrajectory MinimumJerkMove(const mjModel* model, const sim::KitchenLayout& layout, const mjData* data,
                                      const JointVec<double>& delta, double T_s, int num_nodes = 21) {
  JointVec<double> q0;
  for (int j = 0; j < 6; ++j) q0[j] = data->qpos[layout.qpos_adr[j]];
  NodeTrajectory n;
  n.T = T_s;
  n.q.resize(num_nodes, 6);
  n.qd.resize(num_nodes, 6);
  n.qdd.resize(num_nodes, 6);
  n.u.resize(num_nodes, 6);
  sim::DataPtr inv = sim::MakeData(model);
  for (int i = 0; i < num_nodes; ++i) {
    const double s = static_cast<double>(i) / (num_nodes - 1);
    const double p = 10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s;
    const double dp = (30 * s * s - 60 * s * s * s + 30 * s * s * s * s) / T_s;
    const double ddp = (60 * s - 180 * s * s + 120 * s * s * s) / (T_s * T_s);
    n.q.row(i) = (q0 + p * delta).transpose();
    n.qd.row(i) = (dp * delta).transpose();
    n.qdd.row(i) = (ddp * delta).transpose();
    // Feed-forward from MuJoCo's own inverse dynamics at the node.
    mj_copyData(inv.get(), model, data);
    for (int j = 0; j < 6; ++j) {
      inv->qpos[layout.qpos_adr[j]] = n.q(i, j);
      inv->qvel[layout.dof_adr[j]] = n.qd(i, j);
      inv->qacc[layout.dof_adr[j]] = n.qdd(i, j);
    }
    mj_inverse(model, inv.get());
    for (int j = 0; j < 6; ++j) n.u(i, j) = inv->qfrc_inverse[layout.dof_adr[j]];
  }
  return n;
}

}  // namespace spatula::test

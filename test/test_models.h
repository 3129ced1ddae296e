#pragma once

#include <string>

#include "common/node_trajectory.h"
#include "sim/model_loader.h"

namespace spatula::test {

/// A 6-DOF arm unlike the kitchen's on purpose: tilted joint axes, anchors off
/// the body origin, rotated bodies and inertial frames, a welded base and tool,
/// armature and damping, gravity off the z axis, and a free body after the arm.
/// The robot model must agree with MuJoCo on it as well as on the kitchen.
inline const char* kTestArmXml = R"(
<mujoco model="test_arm">
  <compiler angle="radian"/>
  <option gravity="0.4 -0.3 -9.81" timestep="0.002"/>
  <worldbody>
    <body name="side_box" pos="1 1 0"><geom type="box" size=".1 .1 .1" mass="1"/></body>
    <body name="base" pos="0.1 -0.05 0.2" quat="0.98 0 0 0.2">
      <geom type="cylinder" size="0.1 0.05" mass="3"/>
      <body name="l1" pos="0 0 0.1">
        <joint name="j1" axis="0 0 1" pos="0.01 0.02 0" armature="0.02" damping="0.3"/>
        <geom type="capsule" fromto="0 0 0 0 0 0.3" size="0.05" mass="2"/>
        <geom type="box" pos="0.05 0 0.1" euler="0.2 0.1 0" size="0.03 0.04 0.05" mass="0.5"/>
        <body name="l2" pos="0 0.05 0.3" quat="0.9 0.1 0.2 0.3">
          <joint name="j2" axis="0 1 0" pos="0 0 0.02" armature="0.01"/>
          <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.04" mass="3"/>
          <body name="l3" pos="0.4 0 0">
            <joint name="j3" axis="0.1 1 0.05" pos="0 0 0" damping="0.1"/>
            <geom type="box" pos="0.15 0 0.02" size="0.15 0.03 0.03" mass="1.5"/>
            <body name="l4" pos="0.3 0 0.02" euler="0 0.3 0">
              <joint name="j4" axis="1 0 0" pos="0.01 0 0"/>
              <geom type="cylinder" fromto="0 0 0 0.1 0 0" size="0.03" mass="0.8"/>
              <body name="l5" pos="0.1 0 0">
                <joint name="j5" axis="0 1 0" armature="0.005"/>
                <geom type="sphere" pos="0.02 0.01 0" size="0.03" mass="0.5"/>
                <body name="l6" pos="0.05 0 0" quat="0.7 0.7 0 0">
                  <joint name="j6" axis="1 0 0"/>
                  <geom type="box" pos="0.02 0 0" size="0.01 0.03 0.03" mass="0.2"/>
                  <body name="tool" pos="0.05 0 -0.08" euler="0.1 0.2 0.3">
                    <geom type="box" pos="0.07 0 0" size="0.07 0.06 0.001" mass="0.25"/>
                    <site name="tip" pos="0.07 0.01 0.002" euler="0 0.1 0.2"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="puck" pos="0.6 0 0.1">
      <freejoint/>
      <geom type="cylinder" size="0.05 0.0075" mass="0.11"/>
    </body>
  </worldbody>
</mujoco>
)";

/// The kitchen world shipped in sim/models/.
inline std::string KitchenModelPath() { return sim::ResolveRepoPath(sim::kDefaultModelPath); }

/// A trajectory that holds the joint angles `q` (rad) at rest for `T` s:
/// two nodes, zero speeds, accelerations and torques.
inline NodeTrajectory Hold(const JointVec<double>& q, double T) {
  NodeTrajectory n;
  n.T = T;
  n.q = q.transpose().replicate(2, 1);
  n.qd.setZero(2, kNumJoints);
  n.qdd.setZero(2, kNumJoints);
  n.u.setZero(2, kNumJoints);
  return n;
}

}  // namespace spatula::test

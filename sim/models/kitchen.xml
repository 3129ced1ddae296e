<!--
  spatula kitchen world: a 6-DOF industrial arm with a dog-leg spatula in
  front of a flat-top grill (Kolathaya et al., "Direct Collocation for Dynamic
  Behaviors with Nonprehensile Contacts: Application to Flipping Burgers").
  Written for MuJoCo 2.2.2. SI units, radians. World frame: origin at the
  arm's base on the counter top, z up, +x toward the grill. See README.md.
-->
<mujoco model="spatula_kitchen">
  <compiler angle="radian" autolimits="false"/>

  <!-- 1 ms: the grill's stiff contact (time constant 5 ms) wants at least
       a few steps per time constant (MuJoCo's safety clamp is 2), and an
       open-loop flip that lands all nine Table I burgers upside down at
       1 ms misses two of them at 2 ms. Elliptic cones: isotropic Coulomb
       friction, like the circular cone of Constraint 8 (eq. 20). multiccd
       gives the patty's core cylinder several contacts on a flat face
       instead of one; the rim capsules would keep it flat anyway. -->
  <option timestep="0.001" gravity="0 0 -9.81" cone="elliptic" integrator="Euler">
    <flag multiccd="enable"/>
  </option>

  <statistic center="0.55 -0.1 0.3" extent="1.0"/>

  <!-- Llvmpipe-friendly rendering: no shadow map, no multisampling. The
       lights sum to about 0.6 on a face turned up: a raw patty's red stays
       below 255 under a warm lamp 30 % brighter and an exposure 40 % longer
       (the industrial profile's corner), and the grill's darkest bars stay
       above the read noise in its dimmest. -->
  <visual>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.15 0.15 0.15" diffuse="0.2 0.2 0.2" specular="0.03 0.03 0.03"/>
    <global offwidth="640" offheight="480"/>
  </visual>

  <!-- The grill's top: cast-iron grate bars, grease and wear
       (scripts/make_grill_texture.py writes grill_top.png). Stretched over
       each face of the grill's box; its sides are seen edge-on only. -->
  <asset>
    <texture name="grill_top" type="2d" file="grill_top.png"/>
    <material name="grill_top" texture="grill_top" texrepeat="1 1" specular="0.3" shininess="0.2"/>
    <!-- The overhead camera's calibration markers (vision/calibration_markers.h;
         build/release/vision/make_marker_textures writes marker_<id>.png):
         ArUco DICT_4X4_50, each on a white quiet zone. -->
    <texture name="marker_0" type="2d" file="marker_0.png"/>
    <texture name="marker_1" type="2d" file="marker_1.png"/>
    <texture name="marker_2" type="2d" file="marker_2.png"/>
    <texture name="marker_3" type="2d" file="marker_3.png"/>
    <material name="marker_0" texture="marker_0" specular="0" shininess="0"/>
    <material name="marker_1" texture="marker_1" specular="0" shininess="0"/>
    <material name="marker_2" texture="marker_2" specular="0" shininess="0"/>
    <material name="marker_3" texture="marker_3" specular="0" shininess="0"/>
  </asset>

  <custom>
    <!-- MJCF has no joint speed limit: rad/s, joint1..joint6 (paper's robot). -->
    <numeric name="joint_speed_limits" data="6.45 5.41 7.16 9.60 9.51 17.45"/>
    <numeric name="burger_diameter" data="0.10"/>
    <numeric name="burger_thickness" data="0.015"/>
    <numeric name="burger_mass" data="0.11"/>
    <!-- Where the arm reaches a burger on the grill: the x and y ranges of
         its centre, m, world (lower, upper). Inverse kinematics was checked
         over this region (README.md). The planner lets a burger lie where
         this overlaps the grill's top face shrunk by the burger's radius and
         grill_edge_margin. -->
    <numeric name="grill_reach_x" data="0.55 0.95"/>
    <numeric name="grill_reach_y" data="-0.55 0.25"/>
    <!-- How far inside the grill's edge a burger's rim stays, m. -->
    <numeric name="grill_edge_margin" data="0.01"/>
    <!-- Constraint 1: the box the spatula centre stays in, m, world (x y z of
         its lower and upper corners): the grill, the tray and the air above
         them, short of the robot's base. -->
    <numeric name="workspace_lower" data="0.15 -0.80 0.0"/>
    <numeric name="workspace_upper" data="1.05 0.80 1.0"/>
  </custom>

  <!-- Collision bits. Robot geoms: contype 2, conaffinity 1, so robot-robot
       pairs (2 & 1 = 0) never collide, while robot-environment and
       robot-burger pairs do. Environment: 1/1. Burger: 1/3 (touches
       everything, including other burgers). -->
  <default>
    <geom contype="1" conaffinity="1" condim="3" friction="0.8 0.005 0.0001"/>
    <joint limited="true" damping="0" frictionloss="0"/>
    <motor gear="1" ctrllimited="true"/>
    <default class="robot">
      <geom contype="2" conaffinity="1" rgba="0.93 0.55 0.1 1"/>
    </default>
    <default class="tool">
      <!-- priority 2 (above the grill's 1 and the burger's 0): the blade's
           own friction 0.4 decides both blade-burger and blade-grill
           contacts; MuJoCo would otherwise take the larger of the two. -->
      <geom contype="2" conaffinity="1" priority="2" friction="0.4 0.005 0.0001"
            rgba="0.78 0.8 0.82 1"/>
    </default>
    <default class="burger">
      <geom contype="1" conaffinity="3" priority="0" friction="0.4 0.005 0.0001"
            rgba="0.55 0.33 0.2 1"/>
      <default class="rim">
        <!-- Radius half the patty's thickness; 16 of them close the ring. -->
        <geom type="capsule" size="0.0075 0.0084"/>
      </default>
    </default>
    <default class="mark">
      <geom contype="0" conaffinity="0"/>
    </default>
  </default>

  <worldbody>
    <light name="ceiling" pos="0.6 -0.2 2.5" dir="0 0 -1" directional="true"
           castshadow="false" diffuse="0.25 0.25 0.25" specular="0.05 0.05 0.05"/>

    <!-- Counter top at z = 0 under the robot and the station, to catch a
         dropped patty. -->
    <geom name="counter" type="box" pos="0.40 -0.10 -0.025" size="0.80 0.90 0.025"
          rgba="0.6 0.6 0.62 1"/>
    <!-- Flat-top grill, top face at z = 0.072 m, x in [0.45, 1.05],
         y in [-0.65, 0.35]: every Table I burger and the tip of the tilted
         blade in front of a burger at x = 0.55 lie on it. priority 1 and
         friction 0.8: the grill grips the patty harder than the blade does,
         which is what lets the blade slide under it. The stiff solref keeps
         the landing penetration of a flipped patty near 1 mm. -->
    <geom name="grill" type="box" pos="0.75 -0.15 0.036" size="0.30 0.50 0.036"
          priority="1" friction="0.8 0.005 0.0001" solref="0.005 1"
          material="grill_top"/>
    <!-- Splash guards of a commercial griddle, outside the grill top: a tall
         one behind, a side one at -y, and a low one at +y so that a burger
         can be carried over it to the tray. -->
    <geom name="wall_back" type="box" pos="1.06 -0.15 0.161" size="0.01 0.52 0.161"
          rgba="0.7 0.7 0.72 1"/>
    <geom name="wall_left" type="box" pos="0.75 -0.66 0.111" size="0.30 0.01 0.111"
          rgba="0.7 0.7 0.72 1"/>
    <geom name="wall_right" type="box" pos="0.75 0.36 0.061" size="0.30 0.01 0.061"
          rgba="0.7 0.7 0.72 1"/>
    <!-- Side table for finished burgers, top at z = 0.06 m, 40 x 30 cm:
         six patties in two rows of three with 3-5 cm between them (a
         grill service's tray, trials/service.cc). -->
    <geom name="tray" type="box" pos="0.50 0.57 0.03" size="0.20 0.15 0.03"
          rgba="0.85 0.85 0.8 1"/>

    <!-- Calibration markers printed on tiles laid on the counter where the
         overhead camera sees them around the grill and nothing is set down:
         two in front of the grill clear of the arm's base, two beyond the
         low wall clear of the tray (and of the wall's shadow in the view).
         10 cm tiles, the marker 7.5 cm of it. marker_<id>: the geom's name
         carries the marker's id; no contacts. -->
    <geom name="marker_0" type="box" pos="0.32 -0.55 0.0005" size="0.05 0.05 0.0005"
          material="marker_0" contype="0" conaffinity="0"/>
    <geom name="marker_1" type="box" pos="0.32 -0.30 0.0005" size="0.05 0.05 0.0005"
          material="marker_1" contype="0" conaffinity="0"/>
    <geom name="marker_2" type="box" pos="0.82 0.50 0.0005" size="0.05 0.05 0.0005"
          material="marker_2" contype="0" conaffinity="0"/>
    <geom name="marker_3" type="box" pos="1.04 0.50 0.0005" size="0.05 0.05 0.0005"
          material="marker_3" contype="0" conaffinity="0"/>

    <!-- Near top-down views. overhead: image up = +x, right = -y; at
         fovy 45 from 1.23 m above the grill it sees 1.36 x 1.02 m. -->
    <camera name="overhead" pos="0.75 -0.15 1.30" xyaxes="0 -1 0 1 0 0" fovy="45"/>
    <camera name="side" pos="0.25 -1.35 0.85" xyaxes="0.952 -0.305 0 0.127 0.396 0.909" fovy="50"/>

    <!-- The arm, after a Fanuc LR Mate 200iD/7L (a1 0.05, d1 0.33, a2 0.44,
         a3 0.035, d6 0.08) but with the forearm d4 = 0.47 m instead of
         0.42: with 0.42 the flat blade at the grill corner (0.95, -0.55) is
         out of reach (it needs 0.875 m from shoulder to wrist centre).
         Zero pose: upper arm vertical, forearm horizontal along +x, joint4
         and joint6 axes along +x, joint5 axis along y; the blade is then
         flat with its tip toward +x. Joint ranges are LR Mate-like and hold
         every grill and tray pose with >= 0.48 rad to spare. Joint damping 0
         (eq. (1) has none); armature = rotor inertia. -->
    <body name="link1" pos="0 0 0">
      <joint name="joint1" type="hinge" axis="0 0 1" range="-2.96 2.96" armature="0.04"/>
      <geom name="link1_base" class="robot" type="cylinder" fromto="0 0 0.01 0 0 0.22"
            size="0.10" mass="3.0"/>
      <geom name="link1_tower" class="robot" type="capsule" fromto="0 0 0.20 0.05 0 0.30"
            size="0.08" mass="1.0"/>
      <geom name="link1_shoulder" class="robot" type="cylinder"
            fromto="0.05 -0.08 0.33 0.05 0.08 0.33" size="0.075" mass="1.0"/>
      <!-- Shoulder: a1 = 0.05 m forward, 0.33 m up. -->
      <body name="link2" pos="0.05 0 0.33">
        <joint name="joint2" type="hinge" axis="0 1 0" range="-1.57 2.2" armature="0.04"/>
        <!-- The upper arm sits beside the forearm's plane (as on a Fanuc LR
             Mate) so that the elbow can fold for the near scoops. -->
        <geom name="link2_arm" class="robot" type="capsule" fromto="0 0.095 0 0 0.095 0.44"
              size="0.045" mass="5.0"/>
        <geom name="link2_elbow" class="robot" type="cylinder"
              fromto="0 0.14 0.44 0 -0.06 0.44" size="0.06" mass="1.0"/>
        <!-- Elbow: a2 = 0.44 m above the shoulder. -->
        <body name="link3" pos="0 0 0.44">
          <joint name="joint3" type="hinge" axis="0 1 0" range="-2.4 1.7" armature="0.02"/>
          <!-- Forearm housing (motors behind the elbow), on the forearm axis
               a3 = 0.035 m above the elbow axis. -->
          <geom name="link3_housing" class="robot" type="capsule"
                fromto="-0.10 0 0.035 0.12 0 0.035" size="0.06" mass="3.0"/>
          <body name="link4" pos="0.15 0 0.035">
            <joint name="joint4" type="hinge" axis="1 0 0" range="-3.3 3.3" armature="0.01"/>
            <geom name="link4_forearm" class="robot" type="capsule" fromto="0 0 0 0.29 0 0"
                  size="0.045" mass="2.0"/>
            <!-- Wrist centre: d4 = 0.47 m from the elbow along the forearm. -->
            <body name="link5" pos="0.32 0 0">
              <joint name="joint5" type="hinge" axis="0 1 0" range="-2.18 2.18" armature="0.005"/>
              <geom name="link5_hub" class="robot" type="cylinder"
                    fromto="0 -0.05 0 0 0.05 0" size="0.04" mass="0.5"/>
              <geom name="link5_neck" class="robot" type="capsule" fromto="0 0 0 0.045 0 0"
                    size="0.035" mass="0.3"/>
              <!-- Flange: d6 = 0.08 m beyond the wrist centre. -->
              <body name="link6" pos="0.08 0 0">
                <joint name="joint6" type="hinge" axis="1 0 0" range="-6.28 6.28" armature="0.002"/>
                <geom name="link6_flange" class="robot" type="cylinder"
                      fromto="-0.02 0 0 0 0 0" size="0.032" mass="0.3"/>
                <!-- Dog-leg spatula: the blade is parallel to the flange axis,
                     0.15 m ahead of the flange and 0.11 m below it, so joint6
                     rolls it about an axis along its length (the flip) and the
                     wrist stays 0.11 m above a blade lying on the grill. The
                     thin leg rises backward from above the blade's back edge,
                     away from a patty on the blade; it stops 3 mm above the
                     blade so that only the blade touches a grill it lies on. -->
                <body name="spatula" pos="0 0 0">
                  <geom name="handle_shank" class="tool" type="capsule"
                        fromto="0 0 0 0.035 0 0" size="0.008" mass="0.05"/>
                  <geom name="handle_leg" class="tool" type="capsule"
                        fromto="0.035 0 0 0.085 0 -0.102" size="0.0045" mass="0.05"/>
                  <!-- l_l = 0.14 m, l_w = 0.12 m, 1 mm thick. -->
                  <geom name="blade" class="tool" type="box" pos="0.15 0 -0.11"
                        size="0.07 0.06 0.0005" mass="0.15"/>
                  <site name="spatula_site" pos="0.15 0 -0.11" size="0.005"
                        rgba="1 0 0 1"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>

    <!-- Patty: d = 0.10 m, 15 mm thick, 0.11 kg, a uniform disc. Its bottom
         and top rims are rounded (a core cylinder plus a ring of capsules of
         radius = half the thickness): a sharp-edged cylinder is pushed by the
         1 mm blade front face instead of riding onto it. -->
    <body name="burger" pos="0.75 0 0.0795">
      <freejoint name="burger_free"/>
      <inertial pos="0 0 0" mass="0.11" diaginertia="7.08e-5 7.08e-5 1.375e-4"/>
      <geom name="burger_core" class="burger" type="cylinder" size="0.0425 0.0075"/>
      <geom name="burger_rim0" class="rim" pos="0.0425 0.0000 0" zaxis="0.0000 1.0000 0"/>
      <geom name="burger_rim1" class="rim" pos="0.0393 0.0163 0" zaxis="-0.3827 0.9239 0"/>
      <geom name="burger_rim2" class="rim" pos="0.0301 0.0301 0" zaxis="-0.7071 0.7071 0"/>
      <geom name="burger_rim3" class="rim" pos="0.0163 0.0393 0" zaxis="-0.9239 0.3827 0"/>
      <geom name="burger_rim4" class="rim" pos="0.0000 0.0425 0" zaxis="-1.0000 0.0000 0"/>
      <geom name="burger_rim5" class="rim" pos="-0.0163 0.0393 0" zaxis="-0.9239 -0.3827 0"/>
      <geom name="burger_rim6" class="rim" pos="-0.0301 0.0301 0" zaxis="-0.7071 -0.7071 0"/>
      <geom name="burger_rim7" class="rim" pos="-0.0393 0.0163 0" zaxis="-0.3827 -0.9239 0"/>
      <geom name="burger_rim8" class="rim" pos="-0.0425 0.0000 0" zaxis="0.0000 -1.0000 0"/>
      <geom name="burger_rim9" class="rim" pos="-0.0393 -0.0163 0" zaxis="0.3827 -0.9239 0"/>
      <geom name="burger_rim10" class="rim" pos="-0.0301 -0.0301 0" zaxis="0.7071 -0.7071 0"/>
      <geom name="burger_rim11" class="rim" pos="-0.0163 -0.0393 0" zaxis="0.9239 -0.3827 0"/>
      <geom name="burger_rim12" class="rim" pos="0.0000 -0.0425 0" zaxis="1.0000 0.0000 0"/>
      <geom name="burger_rim13" class="rim" pos="0.0163 -0.0393 0" zaxis="0.9239 0.3827 0"/>
      <geom name="burger_rim14" class="rim" pos="0.0301 -0.0301 0" zaxis="0.7071 0.7071 0"/>
      <geom name="burger_rim15" class="rim" pos="0.0393 -0.0163 0" zaxis="0.3827 0.9239 0"/>
      <!-- Visual only: the top starts raw (pink), the bottom is seared
           (dark brown), so a camera can tell which side is up. -->
      <geom name="burger_top_mark" class="mark" type="cylinder" size="0.040 0.0004"
            pos="0 0 0.0073" rgba="0.80 0.50 0.48 1"/>
      <geom name="burger_bottom_mark" class="mark" type="cylinder" size="0.040 0.0004"
            pos="0 0 -0.0073" rgba="0.42 0.22 0.10 1"/>
    </body>
  </worldbody>

  <actuator>
    <!-- Torque limits of the paper's robot, N m. -->
    <motor name="motor1" joint="joint1" ctrlrange="-150 150"/>
    <motor name="motor2" joint="joint2" ctrlrange="-150 150"/>
    <motor name="motor3" joint="joint3" ctrlrange="-70 70"/>
    <motor name="motor4" joint="joint4" ctrlrange="-20 20"/>
    <motor name="motor5" joint="joint5" ctrlrange="-20 20"/>
    <motor name="motor6" joint="joint6" ctrlrange="-10 10"/>
  </actuator>

  <keyframe>
    <!-- home: the arm parked with the blade flat at (0.38, 0, 0.27) m, in
         front of the grill's near edge and out of the overhead camera's view
         of it, so that the camera sees every burger on the grill before the
         arm moves (the former home, 0 0.11 0.92 0 -1.03 0, held the blade
         over the grill and hid a burger near (0.62, 0.03)). Every trial
         starts here and turn_back returns here. -->
    <key name="home" qpos="0 -0.6 1.4 0 -0.8 0  0.75 0 0.0795 1 0 0 0"/>
  </keyframe>
</mujoco>

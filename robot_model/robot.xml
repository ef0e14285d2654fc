<!--
  Deictic two-arm differential-drive robot.

  Frame convention: the root body "base" has its origin on the floor, midway between the two
  wheel contact points; +x is forward, +y is left, +z is up. Lengths in metres, masses in
  kilograms, angles in radians, forces in newtons, torques in newton-metres.

  The root body has no joint so that scenes can attach it with dm_control.mjcf and add a free
  joint to the attachment frame. Loaded on its own in the MuJoCo viewer (mujoco.viewer) the
  robot is welded to the world origin, which is fine for looking at it and posing joints.

  Collision filtering: robot geoms use contype=2 conaffinity=1, world geoms keep the MuJoCo
  default contype=1 conaffinity=1, so the robot collides with the world but not with itself.
  Every physical parameter below is listed in robot_model/specs.py and docs/robot.md.
-->
<mujoco model="deictic_robot">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast"/>

  <visual>
    <global offwidth="1280" offheight="960"/>
  </visual>

  <asset>
    <material name="chassis" rgba="0.20 0.24 0.30 1"/>
    <material name="bumper" rgba="0.95 0.55 0.10 1"/>
    <material name="rubber" rgba="0.08 0.08 0.08 1"/>
    <material name="metal" rgba="0.70 0.72 0.75 1"/>
    <material name="shell" rgba="0.92 0.92 0.90 1"/>
    <material name="accent" rgba="0.15 0.45 0.80 1"/>
    <material name="sensor" rgba="0.10 0.80 0.30 1"/>
  </asset>

  <default>
    <default class="robot">
      <geom contype="2" conaffinity="1" priority="1" condim="3" friction="0.8 0.01 0.001"
            solref="0.01 1" solimp="0.95 0.99 0.001"/>
      <site group="4"/>
      <default class="wheel">
        <geom type="ellipsoid" size="0.09 0.09 0.02" mass="1.5" material="rubber"
              friction="1.2 0.01 0.001" zaxis="0 1 0"/>
        <default class="wheel_visual">
          <geom type="cylinder" size="0.09 0.02" mass="0" contype="0" conaffinity="0"/>
        </default>
        <joint type="hinge" axis="0 1 0" damping="0.05" armature="0.02"/>
        <velocity kv="20" ctrlrange="-17 17" forcerange="-15 15"/>
      </default>
      <default class="caster">
        <geom type="sphere" size="0.03" mass="0.3" material="metal" condim="1"/>
      </default>
      <default class="bumper">
        <!-- Foam bumper: direct stiffness 30 kN/m and damping 3 kN s/m (over-damped). -->
        <geom type="box" size="0.012 0.095 0.035" mass="0.1" material="bumper"
              solref="-30000 -3000" solimp="0 0.95 0.03"/>
        <site type="box" size="0.03 0.105 0.045" rgba="1 0 0 0.2"/>
      </default>
      <default class="rangefinder">
        <site type="cylinder" size="0.008 0.004" rgba="0.1 0.8 0.3 1" group="2"/>
      </default>
      <default class="shoulder">
        <joint damping="2" armature="0.05"/>
        <position kp="300" kv="20" forcerange="-60 60"/>
      </default>
      <default class="elbow">
        <joint damping="1.5" armature="0.04"/>
        <position kp="200" kv="12" forcerange="-40 40"/>
      </default>
      <default class="wrist">
        <joint damping="0.5" armature="0.01"/>
        <position kp="40" kv="2" forcerange="-10 10"/>
      </default>
      <default class="finger">
        <joint type="slide" range="0 0.04" damping="5" armature="0.01"
              />
        <geom type="box" size="0.008 0.006 0.025" mass="0.05" material="rubber"
              friction="1.5 0.05 0.001" condim="4"/>
        <position kp="500" kv="20" ctrlrange="-0.01 0.04" forcerange="-40 40"/>
        <site type="box" size="0.01 0.004 0.027" rgba="1 0 0 0.3"/>
      </default>
      <default class="head">
        <joint damping="0.5" armature="0.01"/>
        <position kp="30" kv="2" forcerange="-5 5"/>
      </default>
      <default class="upper_arm">
        <geom type="capsule" fromto="0 0 -0.02 0 0 -0.26" size="0.04" mass="1.6"
              material="shell"/>
      </default>
      <default class="forearm">
        <geom type="capsule" fromto="0 0 -0.02 0 0 -0.24" size="0.033" mass="1.0"
              material="shell"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base" childclass="robot">
      <inertial pos="0 0 0.12" mass="30" diaginertia="0.50 0.50 0.86"/>
      <geom name="chassis" type="cylinder" pos="0 0 0.14" size="0.24 0.09" mass="0"
            material="chassis"/>
      <geom name="deck" type="cylinder" pos="0 0 0.235" size="0.2 0.005" mass="0"
            material="accent" contype="0" conaffinity="0"/>
      <geom name="caster_front" class="caster" pos="0.20 0 0.03"/>
      <geom name="caster_back" class="caster" pos="-0.20 0 0.03"/>
      <geom name="caster_front_mount" type="cylinder" pos="0.20 0 0.055" size="0.035 0.01"
            mass="0" material="metal" contype="0" conaffinity="0"/>
      <geom name="caster_back_mount" type="cylinder" pos="-0.20 0 0.055" size="0.035 0.01"
            mass="0" material="metal" contype="0" conaffinity="0"/>

      <!-- Bumper ring: eight segments at radius 0.25 m, each inside its own touch site. -->
      <geom name="bumper_front" class="bumper" pos="0.25 0 0.085"/>
      <geom name="bumper_front_left" class="bumper" pos="0.17678 0.17678 0.085"
            euler="0 0 0.7854"/>
      <geom name="bumper_left" class="bumper" pos="0 0.25 0.085" euler="0 0 1.5708"/>
      <geom name="bumper_back_left" class="bumper" pos="-0.17678 0.17678 0.085"
            euler="0 0 2.3562"/>
      <geom name="bumper_back" class="bumper" pos="-0.25 0 0.085" euler="0 0 3.1416"/>
      <geom name="bumper_back_right" class="bumper" pos="-0.17678 -0.17678 0.085"
            euler="0 0 -2.3562"/>
      <geom name="bumper_right" class="bumper" pos="0 -0.25 0.085" euler="0 0 -1.5708"/>
      <geom name="bumper_front_right" class="bumper" pos="0.17678 -0.17678 0.085"
            euler="0 0 -0.7854"/>
      <site name="bumper_front" class="bumper" pos="0.25 0 0.085"/>
      <site name="bumper_front_left" class="bumper" pos="0.17678 0.17678 0.085"
            euler="0 0 0.7854"/>
      <site name="bumper_left" class="bumper" pos="0 0.25 0.085" euler="0 0 1.5708"/>
      <site name="bumper_back_left" class="bumper" pos="-0.17678 0.17678 0.085"
            euler="0 0 2.3562"/>
      <site name="bumper_back" class="bumper" pos="-0.25 0 0.085" euler="0 0 3.1416"/>
      <site name="bumper_back_right" class="bumper" pos="-0.17678 -0.17678 0.085"
            euler="0 0 -2.3562"/>
      <site name="bumper_right" class="bumper" pos="0 -0.25 0.085" euler="0 0 -1.5708"/>
      <site name="bumper_front_right" class="bumper" pos="0.17678 -0.17678 0.085"
            euler="0 0 -0.7854"/>

      <!-- Ultrasonic range finders: eight rays at 45 degree spacing, z axis points outward. -->
      <site name="range_front" class="rangefinder" pos="0.245 0 0.19" zaxis="1 0 0"/>
      <site name="range_front_left" class="rangefinder" pos="0.17324 0.17324 0.19"
            zaxis="1 1 0"/>
      <site name="range_left" class="rangefinder" pos="0 0.245 0.19" zaxis="0 1 0"/>
      <site name="range_back_left" class="rangefinder" pos="-0.17324 0.17324 0.19"
            zaxis="-1 1 0"/>
      <site name="range_back" class="rangefinder" pos="-0.245 0 0.19" zaxis="-1 0 0"/>
      <site name="range_back_right" class="rangefinder" pos="-0.17324 -0.17324 0.19"
            zaxis="-1 -1 0"/>
      <site name="range_right" class="rangefinder" pos="0 -0.245 0.19" zaxis="0 -1 0"/>
      <site name="range_front_right" class="rangefinder" pos="0.17324 -0.17324 0.19"
            zaxis="1 -1 0"/>

      <site name="imu" pos="0 0 0.15" size="0.01"/>
      <site name="base_rfid_reader" type="cylinder" pos="0 0 0.012" size="0.04 0.002"
            rgba="0.9 0.2 0.9 0.5"/>

      <body name="left_wheel" pos="0 0.18 0.09">
        <joint name="left_wheel" class="wheel"/>
        <geom name="left_wheel" class="wheel"/>
        <geom name="left_tyre" class="wheel_visual"/>
      </body>
      <body name="right_wheel" pos="0 -0.18 0.09">
        <joint name="right_wheel" class="wheel"/>
        <geom name="right_wheel" class="wheel"/>
        <geom name="right_tyre" class="wheel_visual"/>
      </body>

      <!-- Telescoping torso: the frame sits on the shoulder line, 0.55 m to 1.25 m high. -->
      <body name="torso" pos="0 0 0.55">
        <joint name="torso_lift" type="slide" axis="0 0 1" range="0 0.7" damping="200"
               armature="1"/>
        <geom name="torso_column" type="box" pos="-0.04 0 -0.25" size="0.06 0.07 0.22"
              mass="4" material="metal"/>
        <geom name="chest" type="box" pos="-0.02 0 0" size="0.09 0.15 0.08" mass="5"
              material="shell"/>
        <geom name="chest_stripe" type="box" pos="0.072 0 0.01" size="0.001 0.12 0.02"
              mass="0" material="accent" contype="0" conaffinity="0"/>

        <body name="head_pan_link" pos="-0.02 0 0.1">
          <joint name="head_pan" type="hinge" axis="0 0 1" range="-1.75 1.75" class="head"/>
          <geom name="neck" type="cylinder" pos="0 0 0.03" size="0.025 0.03" mass="0.3"
                material="metal"/>
          <body name="head" pos="0 0 0.1">
            <joint name="head_tilt" type="hinge" axis="0 1 0" range="-0.6 1.2" class="head"/>
            <geom name="head" type="box" size="0.06 0.1 0.05" mass="1.0" material="shell"/>
            <geom name="head_visor" type="box" pos="0.058 0 0.005" size="0.004 0.085 0.022"
                  mass="0" material="rubber" contype="0" conaffinity="0"/>
            <camera name="head_rgbd" pos="0.065 0 0.005" xyaxes="0 -1 0 0 0 1" fovy="58"/>
          </body>
        </body>

        <body name="left_shoulder_link" pos="0 0.2 0">
          <joint name="left_shoulder_pitch" type="hinge" axis="0 1 0" range="-3.0 1.2"
                 class="shoulder"/>
          <geom name="left_shoulder" type="sphere" size="0.05" mass="0.8" material="accent"/>
          <body name="left_upper_arm" pos="0 0.02 0">
            <joint name="left_shoulder_roll" type="hinge" axis="1 0 0" range="-0.6 2.6"
                   class="shoulder"/>
            <joint name="left_shoulder_yaw" type="hinge" axis="0 0 1" range="-2.6 2.6"
                   class="shoulder"/>
            <geom name="left_upper_arm" class="upper_arm"/>
            <body name="left_forearm" pos="0 0 -0.28">
              <joint name="left_elbow" type="hinge" axis="0 1 0" range="-2.5 0" class="elbow"/>
              <joint name="left_forearm_roll" type="hinge" axis="0 0 1" range="-2.8 2.8"
                     class="wrist"/>
              <geom name="left_elbow" type="sphere" size="0.04" mass="0.3" material="accent"/>
              <geom name="left_forearm" class="forearm"/>
              <body name="left_wrist" pos="0 0 -0.26">
                <joint name="left_wrist_pitch" type="hinge" axis="0 1 0" range="-2.3 2.3"
                       class="wrist"/>
                <joint name="left_wrist_roll" type="hinge" axis="0 0 1" range="-2.9 2.9"
                       class="wrist"/>
                <geom name="left_wrist" type="cylinder" pos="0 0 -0.015" size="0.03 0.015"
                      mass="0.3" material="accent"/>
                <geom name="left_palm" type="box" pos="0 0 -0.05" size="0.025 0.05 0.02"
                      mass="0.3" material="metal"/>
                <camera name="left_wrist_camera" pos="0.03 0 -0.05" xyaxes="0 -1 0 1 0 0"
                        fovy="70"/>
                <site name="left_hand_rfid_reader" type="box" pos="0 0 -0.07"
                      size="0.02 0.02 0.002" rgba="0.9 0.2 0.9 0.5"/>
                <site name="left_hand" pos="0 0 -0.11" size="0.01" rgba="1 1 0 1"/>
                <body name="left_finger_a" pos="0 0.006 -0.095">
                  <joint name="left_finger_a" class="finger" axis="0 1 0"/>
                  <geom name="left_finger_a" class="finger" pos="0 0.006 0"/>
                  <site name="left_fingertip_a" class="finger" pos="0 0 0"/>
                </body>
                <body name="left_finger_b" pos="0 -0.006 -0.095">
                  <joint name="left_finger_b" class="finger" axis="0 -1 0"/>
                  <geom name="left_finger_b" class="finger" pos="0 -0.006 0"/>
                  <site name="left_fingertip_b" class="finger" pos="0 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>

        <body name="right_shoulder_link" pos="0 -0.2 0">
          <joint name="right_shoulder_pitch" type="hinge" axis="0 1 0" range="-3.0 1.2"
                 class="shoulder"/>
          <geom name="right_shoulder" type="sphere" size="0.05" mass="0.8" material="accent"/>
          <body name="right_upper_arm" pos="0 -0.02 0">
            <joint name="right_shoulder_roll" type="hinge" axis="1 0 0" range="-2.6 0.6"
                   class="shoulder"/>
            <joint name="right_shoulder_yaw" type="hinge" axis="0 0 1" range="-2.6 2.6"
                   class="shoulder"/>
            <geom name="right_upper_arm" class="upper_arm"/>
            <body name="right_forearm" pos="0 0 -0.28">
              <joint name="right_elbow" type="hinge" axis="0 1 0" range="-2.5 0"
                     class="elbow"/>
              <joint name="right_forearm_roll" type="hinge" axis="0 0 1" range="-2.8 2.8"
                     class="wrist"/>
              <geom name="right_elbow" type="sphere" size="0.04" mass="0.3" material="accent"/>
              <geom name="right_forearm" class="forearm"/>
              <body name="right_wrist" pos="0 0 -0.26">
                <joint name="right_wrist_pitch" type="hinge" axis="0 1 0" range="-2.3 2.3"
                       class="wrist"/>
                <joint name="right_wrist_roll" type="hinge" axis="0 0 1" range="-2.9 2.9"
                       class="wrist"/>
                <geom name="right_wrist" type="cylinder" pos="0 0 -0.015" size="0.03 0.015"
                      mass="0.3" material="accent"/>
                <geom name="right_palm" type="box" pos="0 0 -0.05" size="0.025 0.05 0.02"
                      mass="0.3" material="metal"/>
                <camera name="right_wrist_camera" pos="0.03 0 -0.05" xyaxes="0 -1 0 1 0 0"
                        fovy="70"/>
                <site name="right_hand_rfid_reader" type="box" pos="0 0 -0.07"
                      size="0.02 0.02 0.002" rgba="0.9 0.2 0.9 0.5"/>
                <site name="right_hand" pos="0 0 -0.11" size="0.01" rgba="1 1 0 1"/>
                <body name="right_finger_a" pos="0 0.006 -0.095">
                  <joint name="right_finger_a" class="finger" axis="0 1 0"/>
                  <geom name="right_finger_a" class="finger" pos="0 0.006 0"/>
                  <site name="right_fingertip_a" class="finger" pos="0 0 0"/>
                </body>
                <body name="right_finger_b" pos="0 -0.006 -0.095">
                  <joint name="right_finger_b" class="finger" axis="0 -1 0"/>
                  <geom name="right_finger_b" class="finger" pos="0 -0.006 0"/>
                  <site name="right_fingertip_b" class="finger" pos="0 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <joint name="left_fingers" joint1="left_finger_b" joint2="left_finger_a"
           polycoef="0 1 0 0 0" solref="0.004 1"/>
    <joint name="right_fingers" joint1="right_finger_b" joint2="right_finger_a"
           polycoef="0 1 0 0 0" solref="0.004 1"/>
  </equality>

  <actuator>
    <velocity name="left_wheel" joint="left_wheel" class="wheel"/>
    <velocity name="right_wheel" joint="right_wheel" class="wheel"/>
    <position name="torso_lift" joint="torso_lift" class="robot" kp="30000" kv="3000"
              ctrlrange="0 0.7" forcerange="-1500 1500"/>
    <position name="head_pan" joint="head_pan" class="head" ctrlrange="-1.75 1.75"/>
    <position name="head_tilt" joint="head_tilt" class="head" ctrlrange="-0.6 1.2"/>
    <position name="left_shoulder_pitch" joint="left_shoulder_pitch" class="shoulder"
              ctrlrange="-3.0 1.2"/>
    <position name="left_shoulder_roll" joint="left_shoulder_roll" class="shoulder"
              ctrlrange="-0.6 2.6"/>
    <position name="left_shoulder_yaw" joint="left_shoulder_yaw" class="shoulder"
              ctrlrange="-2.6 2.6"/>
    <position name="left_elbow" joint="left_elbow" class="elbow" ctrlrange="-2.5 0"/>
    <position name="left_forearm_roll" joint="left_forearm_roll" class="wrist"
              ctrlrange="-2.8 2.8"/>
    <position name="left_wrist_pitch" joint="left_wrist_pitch" class="wrist"
              ctrlrange="-2.3 2.3"/>
    <position name="left_wrist_roll" joint="left_wrist_roll" class="wrist"
              ctrlrange="-2.9 2.9"/>
    <position name="left_gripper" joint="left_finger_a" class="finger"/>
    <position name="right_shoulder_pitch" joint="right_shoulder_pitch" class="shoulder"
              ctrlrange="-3.0 1.2"/>
    <position name="right_shoulder_roll" joint="right_shoulder_roll" class="shoulder"
              ctrlrange="-2.6 0.6"/>
    <position name="right_shoulder_yaw" joint="right_shoulder_yaw" class="shoulder"
              ctrlrange="-2.6 2.6"/>
    <position name="right_elbow" joint="right_elbow" class="elbow" ctrlrange="-2.5 0"/>
    <position name="right_forearm_roll" joint="right_forearm_roll" class="wrist"
              ctrlrange="-2.8 2.8"/>
    <position name="right_wrist_pitch" joint="right_wrist_pitch" class="wrist"
              ctrlrange="-2.3 2.3"/>
    <position name="right_wrist_roll" joint="right_wrist_roll" class="wrist"
              ctrlrange="-2.9 2.9"/>
    <position name="right_gripper" joint="right_finger_a" class="finger"/>
  </actuator>

  <sensor>
    <jointpos name="left_wheel_encoder" joint="left_wheel"/>
    <jointpos name="right_wheel_encoder" joint="right_wheel"/>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_accelerometer" site="imu"/>
    <framequat name="imu_orientation" objtype="site" objname="imu"/>
    <rangefinder name="range_front" site="range_front"/>
    <rangefinder name="range_front_left" site="range_front_left"/>
    <rangefinder name="range_left" site="range_left"/>
    <rangefinder name="range_back_left" site="range_back_left"/>
    <rangefinder name="range_back" site="range_back"/>
    <rangefinder name="range_back_right" site="range_back_right"/>
    <rangefinder name="range_right" site="range_right"/>
    <rangefinder name="range_front_right" site="range_front_right"/>
    <touch name="bumper_front" site="bumper_front"/>
    <touch name="bumper_front_left" site="bumper_front_left"/>
    <touch name="bumper_left" site="bumper_left"/>
    <touch name="bumper_back_left" site="bumper_back_left"/>
    <touch name="bumper_back" site="bumper_back"/>
    <touch name="bumper_back_right" site="bumper_back_right"/>
    <touch name="bumper_right" site="bumper_right"/>
    <touch name="bumper_front_right" site="bumper_front_right"/>
    <touch name="left_fingertip_a" site="left_fingertip_a"/>
    <touch name="left_fingertip_b" site="left_fingertip_b"/>
    <touch name="right_fingertip_a" site="right_fingertip_a"/>
    <touch name="right_fingertip_b" site="right_fingertip_b"/>
    <jointpos name="torso_lift_encoder" joint="torso_lift"/>
    <jointpos name="head_pan_encoder" joint="head_pan"/>
    <jointpos name="head_tilt_encoder" joint="head_tilt"/>
    <!-- Arm joint encoders and gripper finger encoders (finger a; b mirrors it). -->
    <jointpos name="left_shoulder_pitch_encoder" joint="left_shoulder_pitch"/>
    <jointpos name="left_shoulder_roll_encoder" joint="left_shoulder_roll"/>
    <jointpos name="left_shoulder_yaw_encoder" joint="left_shoulder_yaw"/>
    <jointpos name="left_elbow_encoder" joint="left_elbow"/>
    <jointpos name="left_forearm_roll_encoder" joint="left_forearm_roll"/>
    <jointpos name="left_wrist_pitch_encoder" joint="left_wrist_pitch"/>
    <jointpos name="left_wrist_roll_encoder" joint="left_wrist_roll"/>
    <jointpos name="left_gripper_encoder" joint="left_finger_a"/>
    <jointpos name="right_shoulder_pitch_encoder" joint="right_shoulder_pitch"/>
    <jointpos name="right_shoulder_roll_encoder" joint="right_shoulder_roll"/>
    <jointpos name="right_shoulder_yaw_encoder" joint="right_shoulder_yaw"/>
    <jointpos name="right_elbow_encoder" joint="right_elbow"/>
    <jointpos name="right_forearm_roll_encoder" joint="right_forearm_roll"/>
    <jointpos name="right_wrist_pitch_encoder" joint="right_wrist_pitch"/>
    <jointpos name="right_wrist_roll_encoder" joint="right_wrist_roll"/>
    <jointpos name="right_gripper_encoder" joint="right_finger_a"/>
  </sensor>
</mujoco>

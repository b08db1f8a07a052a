<mujoco model="nao-v5">
  <!-- NAO H25 V5 written from shared/nao/NAO_FACTS.md sections 1-4 (no model file, mesh or code copied).
       Frames: x forward, y left, z up; torso body origin = Aldebaran torso frame.
       Masses, CoMs, inertias (about the CoM, tensor convention) = nao_v5_inertials.csv (facts 3.3, URDF S4).
       Link offsets facts 1.1; axes and limits facts 2.1/2.2; sole box = measured outline facts 1.2 (S11).
       Servo gains, damping, armature and torque limits: see zmpwalk/robot/nao_v5_constants.py. -->
  <compiler angle="radian" autolimits="true" inertiafromgeom="auto"/>
  <option timestep="0.002" integrator="implicitfast" gravity="0 0 -9.81"/>
  <visual><global offwidth="1280" offheight="720"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512" rgb1="0.2 0.3 0.4" rgb2="0.3 0.4 0.5"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.1"/>
  </asset>
  <default>
    <joint type="hinge" limited="true"/>
    <default class="leg"/>
    <default class="arm"/>
    <!-- robot geoms collide with the floor only (self-collision off: conaffinity 0) -->
    <geom contype="1" conaffinity="0" condim="3" friction="0.8 0.005 0.0001" solref="0.005 1" rgba="0.85 0.85 0.9 1"/>
    <site group="3"/>
  </default>
  <worldbody>
    <light name="top" pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="grid" contype="0" conaffinity="1" friction="0.8 0.005 0.0001" solref="0.005 1"/>
    <body name="torso" pos="0 0 0.333">
      <freejoint name="root"/>
      <inertial pos="-0.00413 0 0.04342" mass="1.04956" fullinertia="0.00308361 0.0028835 0.0015924 1.43116e-05 -3.30211e-05 -2.70793e-05"/>
      <geom name="torso" type="box" pos="-0.005 0 0.03" size="0.045 0.055 0.075"/>
      <site name="torso" pos="0 0 0" size="0.01"/>
      <site name="imu" pos="-0.008 0.00606 0.027" size="0.01"/>
      <body name="Neck" pos="0 0 0.1265">
        <joint name="HeadYaw" class="arm" axis="0 0 1" range="-2.08567 2.08567" damping="0.02" armature="0.00225810729"/>
        <inertial pos="-1e-05 0 -0.02742" mass="0.07842" fullinertia="1.60324e-05 1.70394e-05 5.53372e-06 1.57e-09 3.16276e-09 -5.295e-08"/>
        <body name="Head" pos="0 0 0">
          <joint name="HeadPitch" class="arm" axis="0 1 0" range="-0.671952 0.514872" damping="0.02" armature="0.00300051684"/>
          <inertial pos="-0.00112 0 0.05258" mass="0.60533" fullinertia="0.000957766 0.000816836 0.000984976 8.78814e-06 5.33702e-06 -2.99579e-05"/>
          <geom name="head" type="sphere" pos="0 0 0.055" size="0.06"/>
        </body>
      </body>
      <body name="LShoulder" pos="0 0.098 0.1">
        <joint name="LShoulderPitch" class="arm" axis="0 1 0" range="-2.08567 2.08567" damping="0.02" armature="0.00225810729"/>
        <inertial pos="-0.00165 -0.02663 0.00014" mass="0.09304" fullinertia="1.83025e-05 1.39005e-05 2.01862e-05 2.06011e-06 1.88776e-09 -3.66592e-07"/>
        <body name="LBicep" pos="0 0 0">
          <joint name="LShoulderRoll" class="arm" axis="0 0 1" range="-0.314159 1.32645" damping="0.02" armature="0.00300051684"/>
          <inertial pos="0.02455 0.00563 0.0033" mass="0.15777" fullinertia="8.7181e-05 0.000274712 0.000241812 -2.53381e-05 -1.4213e-05 4.71439e-07"/>
          <geom name="l_upperarm" type="capsule" fromto="0.015 0 0 0.09 0.015 0" size="0.025"/>
          <body name="LElbow" pos="0.105 0.015 0">
            <joint name="LElbowYaw" class="arm" axis="1 0 0" range="-2.08567 2.08567" damping="0.02" armature="0.00225810729"/>
            <inertial pos="-0.02744 0 -0.00014" mass="0.06483" fullinertia="5.59588e-06 2.66179e-05 2.76294e-05 4.21e-09 2.92241e-07 -1.84e-09"/>
            <body name="LForeArm" pos="0 0 0">
              <joint name="LElbowRoll" class="arm" axis="0 0 1" range="-1.54462 -0.0349066" damping="0.02" armature="0.00300051684"/>
              <inertial pos="0.02556 0.00281 0.00076" mass="0.07761" fullinertia="2.46746e-05 3.83837e-05 3.59708e-05 3.23152e-06 1.58221e-06 1.39194e-07"/>
              <geom name="l_forearm" type="capsule" fromto="0.01 0 0 0.05 0 0" size="0.022"/>
              <body name="l_wrist" pos="0.05595 0 0">
                <!-- hand link mass on WristYaw; no finger joints -->
                <joint name="LWristYaw" class="arm" axis="1 0 0" range="-1.82387 1.82387" damping="0.005" armature="0.00025613721"/>
                <inertial pos="0.03434 -0.00088 0.00308" mass="0.18533" fullinertia="6.86477e-05 0.000135756 0.000133228 1.15465e-07 -2.87254e-06 2.67539e-06"/>
                <geom name="l_hand" type="capsule" fromto="0.01 0 0 0.06 0 -0.01" size="0.02"/>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="LPelvis" pos="0 0.05 -0.085">
        <!-- 45 deg yaw-pitch axis (0, 0.7071, -0.7071), facts 2.1 -->
        <joint name="LHipYawPitch" class="leg" axis="0 0.707106781 -0.707106781" range="-1.14529 0.740718" damping="0.05" armature="0.0101304225"/>
        <inertial pos="-0.00781 -0.01114 0.02661" mass="0.06981" fullinertia="2.3407e-05 4.76355e-05 4.97021e-05 1.07922e-06 -1.76003e-06 2.76058e-06"/>
        <body name="LHip" pos="0 0 0">
          <joint name="LHipRoll" class="leg" axis="1 0 0" range="-0.379435 0.79046" damping="0.05" armature="0.0101304225"/>
          <inertial pos="-0.01549 0.00029 -0.00515" mass="0.14053" fullinertia="2.38445e-05 6.08246e-05 5.43691e-05 -6.53605e-07 7.12893e-06 -2.14072e-07"/>
          <body name="LThigh" pos="0 0 0">
            <joint name="LHipPitch" class="leg" axis="0 1 0" range="-1.53589 0.48398" damping="0.05" armature="0.00428043062"/>
            <inertial pos="0.00138 0.00221 -0.05373" mass="0.38968" fullinertia="0.000509844 0.000465358 0.000301098 2.11296e-06 5.64129e-05 -7.91029e-06"/>
            <geom name="l_thigh" type="capsule" fromto="0 0 -0.015 0 0 -0.085" size="0.03"/>
            <body name="LTibia" pos="0 0 -0.1">
              <joint name="LKneePitch" class="leg" axis="0 1 0" range="-0.0923279 2.11255" damping="0.05" armature="0.00428043062"/>
              <inertial pos="0.00453 0.00225 -0.04936" mass="0.30142" fullinertia="0.000446171 0.000388084 0.000185516 3.70584e-06 -3.09008e-05 6.01953e-06"/>
              <geom name="l_tibia" type="capsule" fromto="0 0 -0.015 0 0 -0.085" size="0.027"/>
              <body name="LAnklePitch" pos="0 0 -0.1029">
                <joint name="LAnklePitch" class="leg" axis="0 1 0" range="-1.18944 0.922581" damping="0.05" armature="0.00428043062"/>
                <inertial pos="0.00045 0.00029 0.00685" mass="0.13416" fullinertia="3.22034e-05 6.7943e-05 5.48269e-05 -8.83212e-09 4.27549e-06 2.84849e-07"/>
                <body name="l_ankle" pos="0 0 0">
                  <joint name="LAnkleRoll" class="leg" axis="1 0 0" range="-0.397761 0.768992" damping="0.05" armature="0.0101304225"/>
                  <inertial pos="0.02542 0.0033 -0.03239" mass="0.17184" fullinertia="8.72911e-05 0.000353024 0.000412846 8.71925e-06 -2.10563e-06 3.73459e-07"/>
                  <!-- sole: measured outline 50 mm behind / 110 mm ahead of the ankle, 38.78 mm inner / 50.02 mm outer (facts 1.2, S11); bottom face = sole plane -->
                  <geom name="l_sole" type="box" pos="0.03 0.00562 -0.04019" size="0.08 0.0444 0.005" rgba="0.3 0.3 0.3 1"/>
                  <site name="l_foot" pos="0 0 -0.04519" size="0.005" rgba="1 0 0 1"/>
                  <site name="l_sole" pos="0.03 0.00562 -0.04519" size="0.005" rgba="0 1 0 1"/>
                  <site name="l_touch_fl" type="box" pos="0.0725 0.03032 -0.04519" size="0.0425 0.0247 0.006" rgba="0 0 1 0.2" group="4"/>
                  <site name="l_touch_fr" type="box" pos="0.0725 -0.01908 -0.04519" size="0.0425 0.0247 0.006" rgba="0 0 1 0.2" group="4"/>
                  <site name="l_touch_rl" type="box" pos="-0.0125 0.03032 -0.04519" size="0.0425 0.0247 0.006" rgba="0 0 1 0.2" group="4"/>
                  <site name="l_touch_rr" type="box" pos="-0.0125 -0.01908 -0.04519" size="0.0425 0.0247 0.006" rgba="0 0 1 0.2" group="4"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="RPelvis" pos="0 -0.05 -0.085">
        <!-- 45 deg yaw-pitch axis (0, 0.7071, +0.7071), facts 2.1 -->
        <joint name="RHipYawPitch" class="leg" axis="0 0.707106781 0.707106781" range="-1.14529 0.740718" damping="0.05" armature="0"/>
        <inertial pos="-0.00781 0.01114 0.02661" mass="0.06981" fullinertia="3.18766e-05 5.18361e-05 5.39657e-05 -1.07152e-06 -1.77295e-06 -7.00664e-06"/>
        <body name="RHip" pos="0 0 0">
          <joint name="RHipRoll" class="leg" axis="1 0 0" range="-0.79046 0.379435" damping="0.05" armature="0.0101304225"/>
          <inertial pos="-0.01549 -0.00029 -0.00515" mass="0.14053" fullinertia="2.38475e-05 6.0824e-05 5.43727e-05 6.12085e-07 7.10235e-06 2.12392e-07"/>
          <body name="RThigh" pos="0 0 0">
            <joint name="RHipPitch" class="leg" axis="0 1 0" range="-1.53589 0.48398" damping="0.05" armature="0.00428043062"/>
            <inertial pos="0.00138 -0.00221 -0.05373" mass="0.38968" fullinertia="0.000510607 0.0004665 0.000301333 -2.02799e-06 5.69893e-05 7.09563e-06"/>
            <geom name="r_thigh" type="capsule" fromto="0 0 -0.015 0 0 -0.085" size="0.03"/>
            <body name="RTibia" pos="0 0 -0.1">
              <joint name="RKneePitch" class="leg" axis="0 1 0" range="-0.0923279 2.11255" damping="0.05" armature="0.00428043062"/>
              <inertial pos="0.00453 -0.00225 -0.04936" mass="0.30142" fullinertia="0.000446921 0.000387711 0.000183741 -3.96872e-06 -3.94009e-05 -5.00034e-06"/>
              <geom name="r_tibia" type="capsule" fromto="0 0 -0.015 0 0 -0.085" size="0.027"/>
              <body name="RAnklePitch" pos="0 0 -0.1029">
                <joint name="RAnklePitch" class="leg" axis="0 1 0" range="-1.1863 0.932006" damping="0.05" armature="0.00428043062"/>
                <inertial pos="0.00045 -0.00029 0.00685" mass="0.13416" fullinertia="3.22017e-05 6.79885e-05 5.48747e-05 4.68321e-08 4.28821e-06 -2.71089e-07"/>
                <body name="r_ankle" pos="0 0 0">
                  <joint name="RAnkleRoll" class="leg" axis="1 0 0" range="-0.768992 0.397761" damping="0.05" armature="0.0101304225"/>
                  <inertial pos="0.02542 -0.0033 -0.03239" mass="0.17184" fullinertia="8.71513e-05 0.000352156 0.000412125 -8.53992e-06 -2.35184e-06 -4.81708e-07"/>
                  <!-- sole: measured outline 50 mm behind / 110 mm ahead of the ankle, 38.78 mm inner / 50.02 mm outer (facts 1.2, S11); bottom face = sole plane -->
                  <geom name="r_sole" type="box" pos="0.03 -0.00562 -0.04019" size="0.08 0.0444 0.005" rgba="0.3 0.3 0.3 1"/>
                  <site name="r_foot" pos="0 0 -0.04519" size="0.005" rgba="1 0 0 1"/>
                  <site name="r_sole" pos="0.03 -0.00562 -0.04519" size="0.005" rgba="0 1 0 1"/>
                  <site name="r_touch_fl" type="box" pos="0.0725 0.01908 -0.04519" size="0.0425 0.0247 0.006" rgba="0 0 1 0.2" group="4"/>
                  <site name="r_touch_fr" type="box" pos="0.0725 -0.03032 -0.04519" size="0.0425 0.0247 0.006" rgba="0 0 1 0.2" group="4"/>
                  <site name="r_touch_rl" type="box" pos="-0.0125 0.01908 -0.04519" size="0.0425 0.0247 0.006" rgba="0 0 1 0.2" group="4"/>
                  <site name="r_touch_rr" type="box" pos="-0.0125 -0.03032 -0.04519" size="0.0425 0.0247 0.006" rgba="0 0 1 0.2" group="4"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="RShoulder" pos="0 -0.098 0.1">
        <joint name="RShoulderPitch" class="arm" axis="0 1 0" range="-2.08567 2.08567" damping="0.02" armature="0.00225810729"/>
        <inertial pos="-0.00165 0.02663 0.00014" mass="0.09304" fullinertia="1.83025e-05 1.39005e-05 2.01862e-05 -2.06011e-06 1.88776e-09 3.66592e-07"/>
        <body name="RBicep" pos="0 0 0">
          <joint name="RShoulderRoll" class="arm" axis="0 0 1" range="-1.32645 0.314159" damping="0.02" armature="0.00300051684"/>
          <inertial pos="0.02455 -0.00563 0.0033" mass="0.15777" fullinertia="0.000103401 0.00027077 0.000254529 5.48849e-05 -1.32643e-05 9.16707e-06"/>
          <geom name="r_upperarm" type="capsule" fromto="0.015 0 0 0.09 -0.015 0" size="0.025"/>
          <body name="RElbow" pos="0.105 -0.015 0">
            <joint name="RElbowYaw" class="arm" axis="1 0 0" range="-2.08567 2.08567" damping="0.02" armature="0.00225810729"/>
            <inertial pos="-0.02744 0 -0.00014" mass="0.06483" fullinertia="5.59588e-06 2.66179e-05 2.76294e-05 4.21e-09 2.92241e-07 -1.84e-09"/>
            <body name="RForeArm" pos="0 0 0">
              <joint name="RElbowRoll" class="arm" axis="0 0 1" range="0.0349066 1.54462" damping="0.02" armature="0.00300051684"/>
              <inertial pos="0.02556 -0.00281 0.00076" mass="0.07761" fullinertia="2.47331e-05 3.84719e-05 3.59319e-05 -3.2418e-06 9.06451e-07 -1.38804e-07"/>
              <geom name="r_forearm" type="capsule" fromto="0.01 0 0 0.05 0 0" size="0.022"/>
              <body name="r_wrist" pos="0.05595 0 0">
                <!-- hand link mass on WristYaw; no finger joints -->
                <joint name="RWristYaw" class="arm" axis="1 0 0" range="-1.82387 1.82387" damping="0.005" armature="0.00025613721"/>
                <inertial pos="0.03434 0.00088 0.00308" mass="0.18533" fullinertia="6.86477e-05 0.000135756 0.000133228 1.13165e-05 -2.87254e-06 3.68003e-06"/>
                <geom name="r_hand" type="capsule" fromto="0.01 0 0 0.06 0 -0.01" size="0.02"/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <equality>
    <!-- one motor drives both hip yaw-pitch hinges (facts 2.1): RHipYawPitch = LHipYawPitch -->
    <joint name="hip_yaw_pitch_coupling" joint1="RHipYawPitch" joint2="LHipYawPitch" polycoef="0 1 0 0 0" solref="0.004 1"/>
  </equality>
  <actuator>
    <position name="HeadYaw" joint="HeadYaw" kp="20" kv="0.2" forcerange="-2.15 2.15" ctrlrange="-2.08567 2.08567"/>
    <position name="HeadPitch" joint="HeadPitch" kp="20" kv="0.2" forcerange="-2.48 2.48" ctrlrange="-0.671952 0.514872"/>
    <position name="LShoulderPitch" joint="LShoulderPitch" kp="20" kv="0.2" forcerange="-2.15 2.15" ctrlrange="-2.08567 2.08567"/>
    <position name="LShoulderRoll" joint="LShoulderRoll" kp="20" kv="0.2" forcerange="-2.48 2.48" ctrlrange="-0.314159 1.32645"/>
    <position name="LElbowYaw" joint="LElbowYaw" kp="20" kv="0.2" forcerange="-2.15 2.15" ctrlrange="-2.08567 2.08567"/>
    <position name="LElbowRoll" joint="LElbowRoll" kp="20" kv="0.2" forcerange="-2.48 2.48" ctrlrange="-1.54462 -0.0349066"/>
    <position name="LWristYaw" joint="LWristYaw" kp="2" kv="0.02" forcerange="-0.48 0.48" ctrlrange="-1.82387 1.82387"/>
    <position name="HipYawPitch" joint="LHipYawPitch" kp="600" kv="6" forcerange="-13.09 13.09" ctrlrange="-1.14529 0.740718"/>
    <position name="LHipRoll" joint="LHipRoll" kp="600" kv="6" forcerange="-13.09 13.09" ctrlrange="-0.379435 0.79046"/>
    <position name="LHipPitch" joint="LHipPitch" kp="600" kv="6" forcerange="-8.51 8.51" ctrlrange="-1.53589 0.48398"/>
    <position name="LKneePitch" joint="LKneePitch" kp="600" kv="6" forcerange="-8.51 8.51" ctrlrange="-0.0923279 2.11255"/>
    <position name="LAnklePitch" joint="LAnklePitch" kp="600" kv="6" forcerange="-8.51 8.51" ctrlrange="-1.18944 0.922581"/>
    <position name="LAnkleRoll" joint="LAnkleRoll" kp="600" kv="6" forcerange="-13.09 13.09" ctrlrange="-0.397761 0.768992"/>
    <position name="RHipRoll" joint="RHipRoll" kp="600" kv="6" forcerange="-13.09 13.09" ctrlrange="-0.79046 0.379435"/>
    <position name="RHipPitch" joint="RHipPitch" kp="600" kv="6" forcerange="-8.51 8.51" ctrlrange="-1.53589 0.48398"/>
    <position name="RKneePitch" joint="RKneePitch" kp="600" kv="6" forcerange="-8.51 8.51" ctrlrange="-0.0923279 2.11255"/>
    <position name="RAnklePitch" joint="RAnklePitch" kp="600" kv="6" forcerange="-8.51 8.51" ctrlrange="-1.1863 0.932006"/>
    <position name="RAnkleRoll" joint="RAnkleRoll" kp="600" kv="6" forcerange="-13.09 13.09" ctrlrange="-0.768992 0.397761"/>
    <position name="RShoulderPitch" joint="RShoulderPitch" kp="20" kv="0.2" forcerange="-2.15 2.15" ctrlrange="-2.08567 2.08567"/>
    <position name="RShoulderRoll" joint="RShoulderRoll" kp="20" kv="0.2" forcerange="-2.48 2.48" ctrlrange="-1.32645 0.314159"/>
    <position name="RElbowYaw" joint="RElbowYaw" kp="20" kv="0.2" forcerange="-2.15 2.15" ctrlrange="-2.08567 2.08567"/>
    <position name="RElbowRoll" joint="RElbowRoll" kp="20" kv="0.2" forcerange="-2.48 2.48" ctrlrange="0.0349066 1.54462"/>
    <position name="RWristYaw" joint="RWristYaw" kp="2" kv="0.02" forcerange="-0.48 0.48" ctrlrange="-1.82387 1.82387"/>
  </actuator>
  <sensor>
    <actuatorfrc name="HeadYaw_torque" actuator="HeadYaw"/>
    <actuatorfrc name="HeadPitch_torque" actuator="HeadPitch"/>
    <actuatorfrc name="LShoulderPitch_torque" actuator="LShoulderPitch"/>
    <actuatorfrc name="LShoulderRoll_torque" actuator="LShoulderRoll"/>
    <actuatorfrc name="LElbowYaw_torque" actuator="LElbowYaw"/>
    <actuatorfrc name="LElbowRoll_torque" actuator="LElbowRoll"/>
    <actuatorfrc name="LWristYaw_torque" actuator="LWristYaw"/>
    <actuatorfrc name="HipYawPitch_torque" actuator="HipYawPitch"/>
    <actuatorfrc name="LHipRoll_torque" actuator="LHipRoll"/>
    <actuatorfrc name="LHipPitch_torque" actuator="LHipPitch"/>
    <actuatorfrc name="LKneePitch_torque" actuator="LKneePitch"/>
    <actuatorfrc name="LAnklePitch_torque" actuator="LAnklePitch"/>
    <actuatorfrc name="LAnkleRoll_torque" actuator="LAnkleRoll"/>
    <actuatorfrc name="RHipRoll_torque" actuator="RHipRoll"/>
    <actuatorfrc name="RHipPitch_torque" actuator="RHipPitch"/>
    <actuatorfrc name="RKneePitch_torque" actuator="RKneePitch"/>
    <actuatorfrc name="RAnklePitch_torque" actuator="RAnklePitch"/>
    <actuatorfrc name="RAnkleRoll_torque" actuator="RAnkleRoll"/>
    <actuatorfrc name="RShoulderPitch_torque" actuator="RShoulderPitch"/>
    <actuatorfrc name="RShoulderRoll_torque" actuator="RShoulderRoll"/>
    <actuatorfrc name="RElbowYaw_torque" actuator="RElbowYaw"/>
    <actuatorfrc name="RElbowRoll_torque" actuator="RElbowRoll"/>
    <actuatorfrc name="RWristYaw_torque" actuator="RWristYaw"/>
    <gyro name="imu_gyro" site="imu"/>
    <accelerometer name="imu_accel" site="imu"/>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <touch name="l_touch_fl" site="l_touch_fl"/>
    <touch name="l_touch_fr" site="l_touch_fr"/>
    <touch name="l_touch_rl" site="l_touch_rl"/>
    <touch name="l_touch_rr" site="l_touch_rr"/>
    <touch name="r_touch_fl" site="r_touch_fl"/>
    <touch name="r_touch_fr" site="r_touch_fr"/>
    <touch name="r_touch_rl" site="r_touch_rl"/>
    <touch name="r_touch_rr" site="r_touch_rr"/>
  </sensor>
  <keyframe>
    <!-- standing: feet side by side under the hips, knees 0.35 rad, torso upright, whole-body CoM 0.2745 m above the soles over the sole centres (x = 0.030 m ahead of the ankles); soles 0.02 mm into the floor (static contact penetration); ctrl = qpos + static holding torque / kp (measured in MuJoCo), so the servos hold this pose; computed with zmpwalk.robot.height.height_for_knee -->
    <key name="standing" qpos="0.0269572 0 0.3281482 1 0 0 0 0 0 1.4 0.2 -1.2 -0.5 0 0 0 -0.0421948 0.35 -0.3078052 0 0 0 -0.0421948 0.35 -0.3078052 0 1.4 -0.2 1.2 0.5 0"
         ctrl="-0 0.000332 1.3913508 0.2065779 -1.2010418 -0.5049338 0.0013161 0.00035 -0.0000476 -0.0419463 0.3501307 -0.3065302 -0.0000739 0.0000493 -0.0420374 0.3500396 -0.3066225 0.0000757 1.3913508 -0.2065778 1.2010418 0.5049338 -0.0013161"/>
  </keyframe>
</mujoco>

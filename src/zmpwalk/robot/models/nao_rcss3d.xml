<mujoco model="nao-rcss3d">
  <!-- RoboCup 3D simulation league NAO (rcssserver3d type 0) written from shared/nao/NAO_FACTS.md section 5.
       rsg frame (x right, y forward) converted to x forward, y left, z up: (x, y, z) = (y_rsg, -x_rsg, z_rsg).
       Body origins are the joint anchors; the torso body origin is the torso box centre.
       Inertia: uniform density of the primitive shapes (MuJoCo computes it from the geom masses).
       Joint spheres (shoulders, elbows, hip1/hip2, ankles) are massive but collider-less.
       Joint signs follow the NAO convention; see zmpwalk/robot/nao_rcss3d_constants.py for the rsg signs. -->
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
    <geom contype="1" conaffinity="0" condim="3" friction="1.0 0.005 0.0001" solref="0.005 1" rgba="0.85 0.85 0.9 1"/>
    <default class="jointsphere"><geom type="sphere" size="0.01" contype="0" conaffinity="0" group="1" rgba="0.9 0.4 0.2 1"/></default>
    <site group="3"/>
  </default>
  <worldbody>
    <light name="top" pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="grid" contype="0" conaffinity="1" friction="1.0 0.005 0.0001" solref="0.005 1"/>
    <body name="torso" pos="0 0 0.385">
      <freejoint name="root"/>
      <geom name="torso" type="box" size="0.05 0.05 0.09" mass="1.2171"/>
      <site name="torso" pos="0 0 0" size="0.01"/>
      <site name="imu" pos="0 0 0" size="0.01"/>
      <body name="neck" pos="0 0 0.09">
        <joint name="HeadYaw" class="arm" axis="0 0 1" range="-2.0943951 2.0943951" damping="0.01" armature="0.00225810729"/>
        <geom name="neck" type="capsule" size="0.015 0.04" mass="0.05"/>
        <body name="head" pos="0 0 0.06">
          <joint name="HeadPitch" class="arm" axis="0 1 0" range="-0.785398163 0.785398163" damping="0.01" armature="0.00300051684"/>
          <geom name="head" type="sphere" pos="0 0 0.005" size="0.065" mass="0.35"/>
        </body>
      </body>
      <body name="lshoulder" pos="0 0.098 0.075">
        <joint name="LShoulderPitch" class="arm" axis="0 1 0" range="-2.0943951 2.0943951" damping="0.01" armature="0.00225810729"/>
        <geom class="jointsphere" mass="0.07"/>
        <body name="lupperarm" pos="0 0 0">
          <joint name="LShoulderRoll" class="arm" axis="0 0 1" range="-0.0174532925 1.65806279" damping="0.01" armature="0.00300051684"/>
          <geom name="lupperarm" type="box" pos="0.02 0.01 0" size="0.04 0.035 0.03" mass="0.15"/>
          <body name="lelbow" pos="0.09 0 0.009">
            <joint name="LElbowYaw" class="arm" axis="1 0 0" range="-2.0943951 2.0943951" damping="0.01" armature="0.00225810729"/>
            <geom class="jointsphere" mass="0.035"/>
            <body name="llowerarm" pos="0 0 0">
              <joint name="LElbowRoll" class="arm" axis="0 0 1" range="-1.57079633 0.0174532925" damping="0.01" armature="0.00300051684"/>
              <geom name="llowerarm" type="box" pos="0.05 0 0" size="0.055 0.025 0.025" mass="0.2"/>
            </body>
          </body>
        </body>
      </body>
      <body name="lhip1" pos="-0.01 0.055 -0.115">
        <joint name="LHipYawPitch" class="leg" axis="0 0.707106781 -0.707106781" range="-1.57079633 0.0174532925" damping="0.01" armature="0.0101304225"/>
        <geom class="jointsphere" mass="0.09"/>
        <body name="lhip2" pos="0 0 0">
          <joint name="LHipRoll" class="leg" axis="1 0 0" range="-0.436332313 0.785398163" damping="0.01" armature="0.0101304225"/>
          <geom class="jointsphere" mass="0.125"/>
          <body name="lthigh" pos="0 0 0">
            <joint name="LHipPitch" class="leg" axis="0 1 0" range="-1.74532925 0.436332313" damping="0.01" armature="0.00428043062"/>
            <geom name="lthigh" type="box" pos="0.01 0 -0.04" size="0.035 0.035 0.07" mass="0.275"/>
            <body name="lshank" pos="0.005 0 -0.12">
              <joint name="LKneePitch" class="leg" axis="0 1 0" range="-0.0174532925 2.26892803" damping="0.01" armature="0.00428043062"/>
              <geom name="lshank" type="box" pos="0.01 0 -0.045" size="0.035 0.04 0.055" mass="0.225"/>
              <body name="lankle" pos="0 0 -0.1">
                <joint name="LAnklePitch" class="leg" axis="0 1 0" range="-1.30899694 0.785398163" damping="0.01" armature="0.00428043062"/>
                <geom class="jointsphere" mass="0.125"/>
                <body name="lfoot" pos="0 0 -0.005">
                  <!-- ankle-roll axis 5 mm below the ankle-pitch axis (facts 5.3) -->
                  <joint name="LAnkleRoll" class="leg" axis="1 0 0" range="-0.785398163 0.436332313" damping="0.01" armature="0.0101304225"/>
                  <geom name="lfoot" type="box" pos="0.03 0 -0.035" size="0.08 0.04 0.01" mass="0.2"/>
                  <site name="l_foot" pos="0 0 -0.045" size="0.005" rgba="1 0 0 1"/>
                  <site name="l_sole" pos="0.03 0 -0.045" size="0.005" rgba="0 1 0 1"/>
                  <site name="l_touch_fl" type="box" pos="0.0725 0.0225 -0.045" size="0.0425 0.0225 0.006" rgba="0 0 1 0.2" group="4"/>
                  <site name="l_touch_fr" type="box" pos="0.0725 -0.0225 -0.045" size="0.0425 0.0225 0.006" rgba="0 0 1 0.2" group="4"/>
                  <site name="l_touch_rl" type="box" pos="-0.0125 0.0225 -0.045" size="0.0425 0.0225 0.006" rgba="0 0 1 0.2" group="4"/>
                  <site name="l_touch_rr" type="box" pos="-0.0125 -0.0225 -0.045" size="0.0425 0.0225 0.006" rgba="0 0 1 0.2" group="4"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="rhip1" pos="-0.01 -0.055 -0.115">
        <joint name="RHipYawPitch" class="leg" axis="0 0.707106781 0.707106781" range="-1.57079633 0.0174532925" damping="0.01" armature="0.0101304225"/>
        <geom class="jointsphere" mass="0.09"/>
        <body name="rhip2" pos="0 0 0">
          <joint name="RHipRoll" class="leg" axis="1 0 0" range="-0.785398163 0.436332313" damping="0.01" armature="0.0101304225"/>
          <geom class="jointsphere" mass="0.125"/>
          <body name="rthigh" pos="0 0 0">
            <joint name="RHipPitch" class="leg" axis="0 1 0" range="-1.74532925 0.436332313" damping="0.01" armature="0.00428043062"/>
            <geom name="rthigh" type="box" pos="0.01 0 -0.04" size="0.035 0.035 0.07" mass="0.275"/>
            <body name="rshank" pos="0.005 0 -0.12">
              <joint name="RKneePitch" class="leg" axis="0 1 0" range="-0.0174532925 2.26892803" damping="0.01" armature="0.00428043062"/>
              <geom name="rshank" type="box" pos="0.01 0 -0.045" size="0.035 0.04 0.055" mass="0.225"/>
              <body name="rankle" pos="0 0 -0.1">
                <joint name="RAnklePitch" class="leg" axis="0 1 0" range="-1.30899694 0.785398163" damping="0.01" armature="0.00428043062"/>
                <geom class="jointsphere" mass="0.125"/>
                <body name="rfoot" pos="0 0 -0.005">
                  <!-- ankle-roll axis 5 mm below the ankle-pitch axis (facts 5.3) -->
                  <joint name="RAnkleRoll" class="leg" axis="1 0 0" range="-0.436332313 0.785398163" damping="0.01" armature="0.0101304225"/>
                  <geom name="rfoot" type="box" pos="0.03 0 -0.035" size="0.08 0.04 0.01" mass="0.2"/>
                  <site name="r_foot" pos="0 0 -0.045" size="0.005" rgba="1 0 0 1"/>
                  <site name="r_sole" pos="0.03 0 -0.045" size="0.005" rgba="0 1 0 1"/>
                  <site name="r_touch_fl" type="box" pos="0.0725 0.0225 -0.045" size="0.0425 0.0225 0.006" rgba="0 0 1 0.2" group="4"/>
                  <site name="r_touch_fr" type="box" pos="0.0725 -0.0225 -0.045" size="0.0425 0.0225 0.006" rgba="0 0 1 0.2" group="4"/>
                  <site name="r_touch_rl" type="box" pos="-0.0125 0.0225 -0.045" size="0.0425 0.0225 0.006" rgba="0 0 1 0.2" group="4"/>
                  <site name="r_touch_rr" type="box" pos="-0.0125 -0.0225 -0.045" size="0.0425 0.0225 0.006" rgba="0 0 1 0.2" group="4"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
      <body name="rshoulder" pos="0 -0.098 0.075">
        <joint name="RShoulderPitch" class="arm" axis="0 1 0" range="-2.0943951 2.0943951" damping="0.01" armature="0.00225810729"/>
        <geom class="jointsphere" mass="0.07"/>
        <body name="rupperarm" pos="0 0 0">
          <joint name="RShoulderRoll" class="arm" axis="0 0 1" range="-1.65806279 0.0174532925" damping="0.01" armature="0.00300051684"/>
          <geom name="rupperarm" type="box" pos="0.02 -0.01 0" size="0.04 0.035 0.03" mass="0.15"/>
          <body name="relbow" pos="0.09 0 0.009">
            <joint name="RElbowYaw" class="arm" axis="1 0 0" range="-2.0943951 2.0943951" damping="0.01" armature="0.00225810729"/>
            <geom class="jointsphere" mass="0.035"/>
            <body name="rlowerarm" pos="0 0 0">
              <joint name="RElbowRoll" class="arm" axis="0 0 1" range="-0.0174532925 1.57079633" damping="0.01" armature="0.00300051684"/>
              <geom name="rlowerarm" type="box" pos="0.05 0 0" size="0.055 0.025 0.025" mass="0.2"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position name="HeadYaw" joint="HeadYaw" kp="20" kv="0.2" forcerange="-10 10" ctrlrange="-2.0943951 2.0943951"/>
    <position name="HeadPitch" joint="HeadPitch" kp="20" kv="0.2" forcerange="-10 10" ctrlrange="-0.785398163 0.785398163"/>
    <position name="LShoulderPitch" joint="LShoulderPitch" kp="20" kv="0.2" forcerange="-10 10" ctrlrange="-2.0943951 2.0943951"/>
    <position name="LShoulderRoll" joint="LShoulderRoll" kp="20" kv="0.2" forcerange="-10 10" ctrlrange="-0.0174532925 1.65806279"/>
    <position name="LElbowYaw" joint="LElbowYaw" kp="20" kv="0.2" forcerange="-10 10" ctrlrange="-2.0943951 2.0943951"/>
    <position name="LElbowRoll" joint="LElbowRoll" kp="20" kv="0.2" forcerange="-10 10" ctrlrange="-1.57079633 0.0174532925"/>
    <position name="LHipYawPitch" joint="LHipYawPitch" kp="600" kv="6" forcerange="-10 10" ctrlrange="-1.57079633 0.0174532925"/>
    <position name="LHipRoll" joint="LHipRoll" kp="600" kv="6" forcerange="-10 10" ctrlrange="-0.436332313 0.785398163"/>
    <position name="LHipPitch" joint="LHipPitch" kp="600" kv="6" forcerange="-10 10" ctrlrange="-1.74532925 0.436332313"/>
    <position name="LKneePitch" joint="LKneePitch" kp="600" kv="6" forcerange="-10 10" ctrlrange="-0.0174532925 2.26892803"/>
    <position name="LAnklePitch" joint="LAnklePitch" kp="600" kv="6" forcerange="-10 10" ctrlrange="-1.30899694 0.785398163"/>
    <position name="LAnkleRoll" joint="LAnkleRoll" kp="600" kv="6" forcerange="-10 10" ctrlrange="-0.785398163 0.436332313"/>
    <position name="RHipYawPitch" joint="RHipYawPitch" kp="600" kv="6" forcerange="-10 10" ctrlrange="-1.57079633 0.0174532925"/>
    <position name="RHipRoll" joint="RHipRoll" kp="600" kv="6" forcerange="-10 10" ctrlrange="-0.785398163 0.436332313"/>
    <position name="RHipPitch" joint="RHipPitch" kp="600" kv="6" forcerange="-10 10" ctrlrange="-1.74532925 0.436332313"/>
    <position name="RKneePitch" joint="RKneePitch" kp="600" kv="6" forcerange="-10 10" ctrlrange="-0.0174532925 2.26892803"/>
    <position name="RAnklePitch" joint="RAnklePitch" kp="600" kv="6" forcerange="-10 10" ctrlrange="-1.30899694 0.785398163"/>
    <position name="RAnkleRoll" joint="RAnkleRoll" kp="600" kv="6" forcerange="-10 10" ctrlrange="-0.436332313 0.785398163"/>
    <position name="RShoulderPitch" joint="RShoulderPitch" kp="20" kv="0.2" forcerange="-10 10" ctrlrange="-2.0943951 2.0943951"/>
    <position name="RShoulderRoll" joint="RShoulderRoll" kp="20" kv="0.2" forcerange="-10 10" ctrlrange="-1.65806279 0.0174532925"/>
    <position name="RElbowYaw" joint="RElbowYaw" kp="20" kv="0.2" forcerange="-10 10" ctrlrange="-2.0943951 2.0943951"/>
    <position name="RElbowRoll" joint="RElbowRoll" kp="20" kv="0.2" forcerange="-10 10" ctrlrange="-0.0174532925 1.57079633"/>
  </actuator>
  <sensor>
    <actuatorfrc name="HeadYaw_torque" actuator="HeadYaw"/>
    <actuatorfrc name="HeadPitch_torque" actuator="HeadPitch"/>
    <actuatorfrc name="LShoulderPitch_torque" actuator="LShoulderPitch"/>
    <actuatorfrc name="LShoulderRoll_torque" actuator="LShoulderRoll"/>
    <actuatorfrc name="LElbowYaw_torque" actuator="LElbowYaw"/>
    <actuatorfrc name="LElbowRoll_torque" actuator="LElbowRoll"/>
    <actuatorfrc name="LHipYawPitch_torque" actuator="LHipYawPitch"/>
    <actuatorfrc name="LHipRoll_torque" actuator="LHipRoll"/>
    <actuatorfrc name="LHipPitch_torque" actuator="LHipPitch"/>
    <actuatorfrc name="LKneePitch_torque" actuator="LKneePitch"/>
    <actuatorfrc name="LAnklePitch_torque" actuator="LAnklePitch"/>
    <actuatorfrc name="LAnkleRoll_torque" actuator="LAnkleRoll"/>
    <actuatorfrc name="RHipYawPitch_torque" actuator="RHipYawPitch"/>
    <actuatorfrc name="RHipRoll_torque" actuator="RHipRoll"/>
    <actuatorfrc name="RHipPitch_torque" actuator="RHipPitch"/>
    <actuatorfrc name="RKneePitch_torque" actuator="RKneePitch"/>
    <actuatorfrc name="RAnklePitch_torque" actuator="RAnklePitch"/>
    <actuatorfrc name="RAnkleRoll_torque" actuator="RAnkleRoll"/>
    <actuatorfrc name="RShoulderPitch_torque" actuator="RShoulderPitch"/>
    <actuatorfrc name="RShoulderRoll_torque" actuator="RShoulderRoll"/>
    <actuatorfrc name="RElbowYaw_torque" actuator="RElbowYaw"/>
    <actuatorfrc name="RElbowRoll_torque" actuator="RElbowRoll"/>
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
    <!-- standing: feet side by side under the hips, knees 0.35 rad, torso upright, whole-body CoM 0.2879 m above the soles over the sole centres (x = 0.030 m ahead of the ankles); soles 0.03 mm into the floor (static contact penetration); ctrl = qpos + static holding torque / kp (measured in MuJoCo), so the servos hold this pose; computed with zmpwalk.robot.height.height_for_knee -->
    <key name="standing" qpos="0.0267606 0 0.38025 1 0 0 0 0 0 1.4 0.2 -1.2 -0.5 0 0 -0.0583646 0.35 -0.2916353 0 0 0 -0.0583646 0.35 -0.2916353 0 1.4 -0.2 1.2 0.5"
         ctrl="0 0 1.3941236 0.2030495 -1.2005739 -0.5026477 0.0002846 0.0000001 -0.0579621 0.3501141 -0.2906035 0.0000001 0.0002846 -0.0000001 -0.0579621 0.3501141 -0.2906035 -0.0000001 1.3941236 -0.2030495 1.2005739 0.5026477"/>
  </keyframe>
</mujoco>

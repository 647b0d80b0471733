<?xml version="1.0"?>
<!--
  A small differential-drive robot with the paper's geometry: wheel radius r = 0.1 m and
  wheel centres b = 0.3 m apart. ROS conventions: base_link, x forward, y left, z up, SI units.

  base_link's origin is R, the midpoint of the wheel axle, at the height of the wheel axes
  (0.1 m above the ground when the robot stands on it).

  Mass 5.05 kg in all; the chassis centre of mass sits 0.1 m behind the axle, so the caster
  carries about a quarter of the weight.

  Collision shapes: the wheels and the caster wheel collide as spheres of their radius. A sphere
  touches the ground straight under its centre, so the rolling radius is the wheel radius; a
  cylinder touches at a rim edge, which biased a commanded circle's radius by -1 % in Bullet.
  Their visuals are cylinders.

  Motors: 1.0 N m each, below the grip of the tyres. Each drive wheel carries about 18 N at rest,
  so at friction 1 it can pass 1.8 N m before it spins; a 1.0 N m motor cannot spin it from
  rest. That is how real drives are sized, and it matters here: while a wheel slides, Bullet
  3.24's multibody friction depends on the robot's heading in the world (see README, "Known
  limitations"). Hard manoeuvres that shift the load (the mixed path's sharp corners) can
  still make a wheel slip briefly.
-->
<robot name="diff_drive">
  <material name="chassis_blue"><color rgba="0.15 0.35 0.75 1"/></material>
  <material name="tyre_black"><color rgba="0.08 0.08 0.08 1"/></material>
  <material name="caster_grey"><color rgba="0.55 0.55 0.55 1"/></material>

  <link name="base_link">
    <!-- box 0.42 x 0.22 x 0.10 m, 3.9 kg: I = m/12 (b^2 + c^2) about each axis -->
    <inertial>
      <origin xyz="-0.10 0 0.06" rpy="0 0 0"/>
      <mass value="3.9"/>
      <inertia ixx="0.018980" ixy="0" ixz="0" iyy="0.060580" iyz="0" izz="0.073060"/>
    </inertial>
    <visual>
      <origin xyz="-0.10 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.42 0.22 0.10"/></geometry>
      <material name="chassis_blue"/>
    </visual>
    <collision>
      <origin xyz="-0.10 0 0.06" rpy="0 0 0"/>
      <geometry><box size="0.42 0.22 0.10"/></geometry>
    </collision>
  </link>

  <!-- Wheels: 0.5 kg cylinders, r = 0.1 m, 0.04 m wide: I_axis = m r^2 / 2,
       I_across = m (3 r^2 + w^2) / 12. The link frame's y is the axle. -->
  <link name="left_wheel">
    <inertial>
      <mass value="0"/>
      <inertia ixx="0.0013167" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0013167"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.04"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.1"/></geometry>
    </collision>
  </link>
  <joint name="left_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="left_wheel"/>
    <origin xyz="0 0.15 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="1.0" velocity="30.0"/>
  </joint>

  <link name="right_wheel">
    <inertial>
      <mass value="0"/>
      <inertia ixx="0.0013167" ixy="0" ixz="0" iyy="0.0025" iyz="0" izz="0.0013167"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.1" length="0.04"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.1"/></geometry>
    </collision>
  </link>
  <joint name="right_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="right_wheel"/>
    <origin xyz="0 -0.15 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="1.0" velocity="30.0"/>
  </joint>

  <!-- Swivel caster: a passive vertical joint 0.28 m behind the axle, a fork that trails the
       caster wheel by 0.03 m, and a passive caster wheel of radius 0.04 m. -->
  <link name="caster_fork">
    <inertial>
      <origin xyz="-0.015 0 -0.03" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="0.00002" ixy="0" ixz="0" iyy="0.00002" iyz="0" izz="0.00001"/>
    </inertial>
    <visual>
      <origin xyz="-0.015 0 -0.03" rpy="0 0 0"/>
      <geometry><box size="0.05 0.03 0.06"/></geometry>
      <material name="caster_grey"/>
    </visual>
    <collision>
      <origin xyz="-0.015 0 -0.025" rpy="0 0 0"/>
      <geometry><box size="0.05 0.03 0.05"/></geometry>
    </collision>
  </link>
  <joint name="caster_swivel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="caster_fork"/>
    <origin xyz="-0.28 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <dynamics damping="0.002" friction="0"/>
  </joint>

  <link name="caster_wheel">
    <!-- 0.1 kg, r = 0.04 m, 0.02 m wide -->
    <inertial>
      <mass value="0.1"/>
      <inertia ixx="0.0000433" ixy="0" ixz="0" iyy="0.00008" iyz="0" izz="0.0000433"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.02"/></geometry>
      <material name="tyre_black"/>
    </visual>
    <collision>
      <geometry><sphere radius="0.04"/></geometry>
    </collision>
  </link>
  <joint name="caster_wheel_joint" type="continuous">
    <parent link="caster_fork"/>
    <child link="caster_wheel"/>
    <origin xyz="-0.03 0 -0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>
</robot>

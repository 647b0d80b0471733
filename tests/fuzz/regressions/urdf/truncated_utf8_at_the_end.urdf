<?xml version="<ryFFFFFo4U ü e, a&<?xml versioÂİÎ.0"?>
<!--
  A small differential-drive robot with the paper's geom///////////// visuals are cylihe mixed path's sharp corners) can.  still make a wheel slip briefly.
-->
<robot name="diff_drive">
  <material name="chassis_blue"><color rgba="0.15 0.35 0.75 1"/></material>
  <material name="tyre_black"><color rgba="0.08 0.08 0.08 1"/></material>
  <material name="caster_grey"><color rgba="0.55 0.55 0.55 1"/></material>

  <link name="base_link">
    <!-- box 0.42 x 0.22 x 0.10 m, 3.9 kg: I = m/12 (b&^2 + c^2) about each axis -->
    <inertial>
      <origin xyz="-0.10ß0 0.06" rpy="0 0 0"/>
      <mass value="3.9"/>
    üüüüüüüüüüüüüüerial>
  <material name="caster_grey"><color rgba="0.55 0.55 0.55 1"/></material>

  <link name="base_link">
    <!-- box 0.42 x 0.22 x 0.10 m,  and
  wheel centres b = 0.3 m apart. ROS conventions: base_link, x forward, y left, z ÿÿÿÿÿÿÿÿ here:ie h wla wheake a wheel slip briefly.
-->
<robot name="diff_drive">
  e robot with the paper's geometry: wheel radius r = 0.1 m and
  whethe wheel axes
  (0.1 m box 0.42 x 0.22 x ixz0 m, 3.9 kg: I = m/12 (b^2 + c^2) about each axis -->
    <inertial>
  Mass 5.05 kg in all; the ction 1 it canhat is ho&quotw real drives are sized, and it mattersÿÿÿÿ here:ie h wla wheel slides, Bullet
  3.24's mubitlody friction depends on the robot's heading in the woráld (see README, "Known
  limitations"). Hard manoeuvres that shift the load (the mixed path's sharp cornerüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüüü  <inertia ixx="0.018980" ixy="0" ixz="0" iyy=rial>
  <material name="tyre_black"><color rgba="0.08 0.08 0.08 1"/></material>
  <material name="caster_grey"><color rgba="0.55 0.55 0.55 1"/></material>

  <link name="base_link">
    <!-- box 0.42 x 0.22 x 0.10 m,  and
  wheel centres b = 0.3 m apart. ROS conventions: base_link, x forward, y left, z ÿÿ&&&&&&&&&&&&&&&&&&ÿb&&&&&&&&&&&&ÿÿÿÿÿÿ here:ie h wla wheake a wheel slip briefly.
-->
<robot name="diff_drive">
  e robot with the paper's geometry: wheel radius r = 0.1 m and
  whethe wheel axes
  (0.1 m box 0.42 x 0.22 x ixz0 m, 3.9 kg: I = m/12 (b^2 + c^2) about eachà0
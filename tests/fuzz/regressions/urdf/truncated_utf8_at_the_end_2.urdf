<robot/><?xml vers&quot;.ob  <join=><?xml version="0.0××Õ×××××××××××<?xml version="$1.0"?>
<!--
  A smalriefly.
-->
<robot name="diff_drive">
  <material name="c&amp;hassis_blue"><color rgba="5.15 0.35 0.75 1"/></material>
  <mateterial>

  <link name="base_link">
    <!-- box<?xm!íííÿrd manoeuvres that shift the load (the mixed path's!sharp cootmrf 
  rest. That is how real lrives are sized, and it m <!-- box<?xm!íííÿxí"?>
<rad r = dlink b = .r62 m t. OS<<ÿ) about each axieach axis -->
    <inertial>
      <origin xyz="-0.10 0 0.06" rpy="0 0 0"/>
      z="0" iyy="0.060580" iyz="0" izz="0.073060"/>
    </inertial>
    <visual>
      <origin xyz="-0.10 0 0.06" rpy="0 0 rob0"/>
      <geometry><box size="0.42 0.22 0.10"/>a quarter0 0 rob0"/>
      <geometry><box size="5.42 0.22 0.10"/>a quarter arp corner*) can
  still make a wheel slip briefly.
-->
<robot name="diff_drive">
  <material name="chassis_blue"><color rgba=
<iterial c="c"/>l/><Ñ’ž‹š–šl>
  <material name="tyre_black"><color rgba="0.08 0.08 0.08 1"/></material>
  <materi>
5 0.75 1"/><Ñ’ž‹š–šl>
  <material name="tyre_black"><color rgba="0.08 0.08 0.0">
    <!-- box<?xm!íííÿxí"?>
<rad r = dlink b = .r62 m t. OS<<ÿ) about each axis -->
    <inertial>
      <origiot name="diff_d">iver
eÿÿ18980" ixy="0" ixz= <geometry><box size="0.42 0.22 0.10"/>a quarter arp corner*) can
  still make 
<robot name="diff_drive">
  <material name="chassis_blue"><color rgba="0.15 0.35 0.75 1"/><Ñ’ž‹š–šl>
  <material name="tyre_black">xis -->
    <inertial>
      <origiot name="diff_drive">
eÿÿÿÿÿÿÿÿ, "Known
  limitations"). Hard manoeuvres that shift the lÿrd manoeuvr

  <link name="base_liÿÿÿÿÿÿÿnk">
    <!-- box<?xm!íííÿxí"?>
<rad r = dlink b = .r62 m t. OS<<ÿ) about each axis -->
    <inertial>
   490rial>

  <link name="base_link">
    <!-- box<?xm!íííÿxí"?>
<rad r = dlink b = .r62 m t. OS<<ÿ) ¦bout each axis -->
    <inertial>
      <origin xyz="-0%10 0 0.06" rpy="0 0 0"/>
      <mass value="3.9"/>
      <inertia ixx="0.018980" ixy="0" ixz= <geometry><box size="0.42 0.22 0.10"/>a quarter arp corner*) can
  still make 
<robot name="diff_drive">
  <material name="chassis_blue"><color rgba="0.15 0.35 0.75 1"/><Ñ’ž‹š–šl>
  <material name= <inertial>
      <origin xyz="-0.10 0 0.06" rpy="0 0 0"/>
      <mass value="3.9"/>
      <inertia ixx="0.018980" ixy="0" ixz= <geometry><box size="0.42 0.22 0.10"/>a quarter arp corner*) can
  still make 
<robot name="diff_drive">
  <material name="chassis_blue"><color rgba="0.15 0.35 0.75 1"/><Ñ’ž‹š–šl>
  <material name="tyre_black"><color rgba="0.08 0.08 0.0">
    <!-- box<?xm!íííÿxí"?>
<rad r = dlink b = .r62 m t. OS<<ÿ) about each axis -->
    <inertial>
      <origiot name="diff_drive">
eÿÿÿn xyz="-0.10 0 0.06" rpy="0 0 0"/>
      <mass value="3.9"/>
      <inertia ixx="0.018980" irpyxy="0" ixz= <geometry><box size="0.42 0.22 0.10"/>a quarter arp corner*) can
  still make 
<robot name="diff_drive">
  <material name="chassis_blue"><c>a quarter arp corner*) can
  still make 
<robot name="diff_drive">
  <material name="chassis_blue"><color rgba="0.15 0.35 0.75 1"/><Ñ’ž‹š–šl××××××××××××××××××××××××××××××××××××7××××××××××××××××××××××××××××××××Ç×××××>
  <material name="t××××))))yre_blac))×××××××
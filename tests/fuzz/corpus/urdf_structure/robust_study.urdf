<?xml version="1.0"?>
<!-- Robust-control study (thesis ch. 4, Annex A): m = 1 kg, k = 2 N/m, b = 0.01 N.s/m, actuator 1/(s/50 + 1) = 50/(s + 50).
     Standard URDF: the carts are links sliding on prismatic joints along x relative to the fixed
     wall. The avcosim:structure element (ignored by URDF parsers) adds what URDF cannot say:
     springs and dampers (k in N/m, b in N.s/m; "wall" is the fixed ground), the actuator
     gain/(s + pole) producing the control force fs from the command u, the cart the disturbance
     force acts on, and the accelerometers. -->
<robot name="robust_study" xmlns:avcosim="https://avcosim.invalid/structure">
  <link name="wall"/>
  <link name="cart1">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="cart2">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="cart3">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="slide1" type="prismatic">
    <parent link="wall"/>
    <child link="cart1"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1000" velocity="100"/>
  </joint>
  <joint name="slide2" type="prismatic">
    <parent link="wall"/>
    <child link="cart2"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1000" velocity="100"/>
  </joint>
  <joint name="slide3" type="prismatic">
    <parent link="wall"/>
    <child link="cart3"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1000" velocity="100"/>
  </joint>
  <avcosim:structure ground="wall">
    <spring from="wall" to="cart1" k="2" b="0.01"/>
    <spring from="cart1" to="cart2" k="2" b="0.01"/>
    <spring from="cart2" to="cart3" k="2" b="0.01"/>
    <spring from="cart3" to="wall" k="2" b="0.01"/>
    <actuator cart="cart3" gain="50" pole="50"/>
    <disturbance cart="cart1"/>
    <accelerometer name="am1" cart="cart1"/>
    <accelerometer name="am2" cart="cart2"/>
    <accelerometer name="am3" cart="cart3"/>
  </avcosim:structure>
</robot>

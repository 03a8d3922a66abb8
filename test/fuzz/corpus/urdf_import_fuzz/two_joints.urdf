<?xml version="1.0"?>
<robot name="seed">
  <link name="base"/>
  <link name="upper"/>
  <link name="lower"/>
  <link name="pad"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/>
    <child link="upper"/>
    <origin xyz="0 0 0.1" rpy="0 0 1.5708"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.57" upper="1.57" velocity="2" effort="1"/>
  </joint>
  <joint name="slide" type="prismatic">
    <parent link="upper"/>
    <child link="lower"/>
    <origin xyz="0.3 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.1" velocity="0.5" effort="1"/>
  </joint>
  <joint name="pad_joint" type="revolute">
    <parent link="upper"/>
    <child link="pad"/>
    <limit lower="0" upper="1" velocity="1" effort="1"/>
    <mimic joint="shoulder" multiplier="-1" offset="0.2"/>
  </joint>
</robot>

<robot name="wheel">
  <link name="chassis"/><link name="hub"/><link name="tyre"/>
  <joint name="spin" type="continuous"><parent link="chassis"/><child link="hub"/></joint>
  <joint name="rim" type="fixed"><parent link="hub"/><child link="tyre"/><origin xyz="0 0.2 0"/></joint>
</robot>

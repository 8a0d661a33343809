<!-- text.xml: geoms and bodies with names, drawn with labels (the driver
     sets mjvOption.label) and, through the low-level mjr API, overlay text
     in two corners. -->
<mujoco model="text">
  <visual>
    <quality shadowsize="1024"/>
  </visual>
  <worldbody>
    <light pos="0 -1 3" dir="0 0.3 -1"/>
    <camera name="view" pos="0 -2.2 1.2" xyaxes="1 0 0 0 0.45 0.9"/>
    <geom name="floor" type="plane" size="2 2 0.1" rgba="0.3 0.3 0.35 1"/>
    <body name="left" pos="-0.5 0 0.3">
      <geom name="cube" type="box" size="0.2 0.2 0.2" rgba="0.8 0.3 0.2 1"/>
    </body>
    <body name="right" pos="0.5 0 0.3">
      <geom name="orb" type="sphere" size="0.2" rgba="0.2 0.5 0.8 1"/>
    </body>
  </worldbody>
</mujoco>

<!-- reflect.xml: a reflective floor textured with the builtin checker, a
     gradient skybox, and shadowed objects above the floor. -->
<mujoco model="reflect">
  <visual>
    <quality shadowsize="1024"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.4 0.6 0.8" rgb2="0 0 0" width="64" height="64"/>
    <texture name="checker" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.8 0.8 0.8" width="64" height="64" mark="edge" markrgb="1 1 1"/>
    <material name="floor" texture="checker" texrepeat="4 4" reflectance="0.3"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <camera name="view" pos="0 -2.8 1.2" xyaxes="1 0 0 0 0.4 0.92"/>
    <geom name="floor" type="plane" size="2 2 0.1" material="floor"/>
    <geom name="ball" type="sphere" pos="0 0 0.4" size="0.25" rgba="0.9 0.6 0.1 1"/>
    <geom name="box" type="box" pos="0.7 0.3 0.2" size="0.15 0.15 0.2" euler="0 0 30" rgba="0.3 0.3 0.9 1"/>
  </worldbody>
</mujoco>

<!-- npot.xml: textures the size MuJoCo's own models and dm_control's
     suite give them, which are not powers of two: a 300x300 checker on a
     reflective floor (dm_control's grid) and a 200x200 gradient skybox
     with random marks (dm_control's is 800x800); also a 2D texture on a box
     (MuJoCo's cube mapping) with a PNG-free builtin. reflect.xml draws the
     same kinds at powers of two. -->
<mujoco model="npot">
  <visual>
    <quality shadowsize="1024"/>
  </visual>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.4 0.6 0.8" rgb2="0 0 0" width="200" height="200"
             mark="random" markrgb="1 1 1" random="0.01"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.1 0.2 0.3" rgb2="0.2 0.3 0.4" width="300" height="300"
             mark="edge" markrgb="0.2 0.3 0.4"/>
    <material name="grid" texture="grid" texrepeat="1 1" texuniform="true" reflectance="0.2"/>
    <texture name="crate" type="cube" builtin="checker" rgb1="0.8 0.5 0.2" rgb2="0.4 0.2 0.1" width="96" height="96"/>
    <material name="crate" texture="crate"/>
  </asset>
  <worldbody>
    <light pos="0 -1 3" dir="0 0.3 -1" castshadow="true"/>
    <camera name="view" pos="0 -2.6 1.2" xyaxes="1 0 0 0 0.42 0.91"/>
    <geom name="floor" type="plane" size="2 2 0.1" material="grid"/>
    <geom name="crate" type="box" pos="0 0 0.3" size="0.3 0.3 0.3" euler="0 0 25" material="crate"/>
  </worldbody>
</mujoco>

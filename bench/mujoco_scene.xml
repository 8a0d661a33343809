<!-- mujoco_scene.xml: bench/mujoco_frame.py's 640x480 frame: two shadow-casting
     lights (a spot and a directional), a reflective floor with the builtin
     checker, a skybox and a dozen lit geoms, at MuJoCo's default quality
     (4096x4096 shadow map, 4x offscreen multisampling). -->
<mujoco model="bench">
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.4 0.6 0.8" rgb2="0 0 0" width="256" height="256"/>
    <texture name="checker" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.8 0.8 0.8" width="300" height="300" mark="edge" markrgb="1 1 1"/>
    <material name="floor" texture="checker" texrepeat="5 5" reflectance="0.2"/>
  </asset>
  <worldbody>
    <light name="spot" pos="1 -1 3" dir="-0.3 0.3 -1" cutoff="45" castshadow="true" diffuse="0.6 0.6 0.6"/>
    <light name="sun" type="directional" pos="0 0 4" dir="0.3 0.4 -1" castshadow="true" diffuse="0.4 0.4 0.4"/>
    <camera name="view" pos="0 -3.2 1.8" xyaxes="1 0 0 0 0.5 0.87"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="floor"/>
    <body name="arm" pos="0 0 0.1">
      <freejoint/>
      <geom type="capsule" fromto="0 0 0.2 0 0 0.8" size="0.1" rgba="0.8 0.5 0.2 1"/>
      <geom type="box" pos="0 0 0.9" size="0.15 0.15 0.1" rgba="0.3 0.3 0.8 1"/>
    </body>
    <geom type="sphere" pos="-0.8 0.3 0.3" size="0.3" rgba="0.9 0.2 0.2 1"/>
    <geom type="sphere" pos="0.8 0.4 0.25" size="0.25" rgba="0.2 0.8 0.3 1"/>
    <geom type="cylinder" pos="0.5 -0.6 0.2" size="0.2 0.2" rgba="0.8 0.8 0.2 1"/>
    <geom type="ellipsoid" pos="-0.5 -0.7 0.2" size="0.3 0.15 0.2" rgba="0.6 0.3 0.8 1"/>
    <geom type="box" pos="1.3 1.2 0.3" size="0.3 0.3 0.3" euler="0 0 20" rgba="0.5 0.5 0.5 1"/>
    <geom type="box" pos="-1.3 1.2 0.2" size="0.2 0.4 0.2" euler="0 0 -30" rgba="0.2 0.6 0.7 1"/>
    <geom type="capsule" fromto="-1 -1.2 0.1 -0.4 -1.5 0.1" size="0.1" rgba="0.9 0.5 0.6 1"/>
    <geom type="sphere" pos="0 1.5 0.5" size="0.5" rgba="0.7 0.7 0.9 0.6"/>
  </worldbody>
</mujoco>

<!-- shadows.xml: shadows from a spot light and from a directional light,
     on a plane, from a box, a sphere and a capsule. The spot's cutoff is 50
     degrees: MuJoCo draws the plane as GL_QUADS, and where the cone's edge
     crosses a quad its vertices' colours jump (lit inside, dark outside), so
     the interior depends on the diagonal the quad is split on, which GL
     leaves to the implementation; ilumina and llvmpipe split on different
     ones (docs/mujoco.md). At 40 degrees 0.6% of the pixels differ by more
     than 8 for that alone, at 35 degrees 3%. -->
<mujoco model="shadows">
  <visual>
    <quality shadowsize="1024"/>
    <headlight ambient="0.1 0.1 0.1" diffuse="0.2 0.2 0.2" specular="0 0 0"/>
  </visual>
  <worldbody>
    <light name="spot" mode="fixed" pos="0.6 -0.4 2.2" dir="-0.25 0.15 -1" cutoff="50" exponent="4"
           diffuse="0.7 0.7 0.7" specular="0.3 0.3 0.3" castshadow="true"/>
    <light name="sun" type="directional" pos="0 0 3" dir="0.4 0.5 -1" diffuse="0.4 0.4 0.4"
           specular="0.1 0.1 0.1" castshadow="true"/>
    <camera name="view" pos="0 -2.6 1.6" xyaxes="1 0 0 0 0.55 0.84"/>
    <geom name="floor" type="plane" size="2 2 0.1" rgba="0.7 0.7 0.65 1"/>
    <geom name="box" type="box" pos="-0.5 0.1 0.25" size="0.2 0.25 0.25" rgba="0.8 0.3 0.2 1"/>
    <geom name="ball" type="sphere" pos="0.3 0.2 0.45" size="0.2" rgba="0.2 0.5 0.8 1"/>
    <geom name="pill" type="capsule" fromto="0.1 -0.5 0.15 0.6 -0.3 0.15" size="0.08" rgba="0.3 0.8 0.3 1"/>
  </worldbody>
</mujoco>

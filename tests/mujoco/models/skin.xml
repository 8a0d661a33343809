<!-- skin.xml: a skinned mesh (a grid of vertices bound to a chain of
     three bodies, bent), which MuJoCo draws from buffer objects. -->
<mujoco model="skin">
  <visual>
    <quality shadowsize="1024"/>
  </visual>
  <worldbody>
    <light pos="0 -1 3" dir="0 0.3 -1" castshadow="true"/>
    <camera name="view" pos="0 -2.2 1.2" xyaxes="1 0 0 0 0.45 0.9"/>
    <geom name="floor" type="plane" size="2 2 0.1" rgba="0.6 0.6 0.6 1"/>
    <body name="b0" pos="-0.6 0 0.5">
      <geom type="sphere" size="0.02" rgba="1 1 1 0"/>
      <body name="b1" pos="0.4 0 0" euler="0 -25 0">
        <geom type="sphere" size="0.02" rgba="1 1 1 0"/>
        <body name="b2" pos="0.4 0 0" euler="0 -25 0">
          <geom type="sphere" size="0.02" rgba="1 1 1 0"/>
        </body>
      </body>
    </body>
  </worldbody>
  <deformable>
    <skin name="sheet" rgba="0.9 0.5 0.2 1" inflate="0.01"
          vertex="-0.6 -0.3 0.5  -0.6 0.3 0.5  -0.2 -0.3 0.5  -0.2 0.3 0.5  0.2 -0.3 0.5  0.2 0.3 0.5  0.6 -0.3 0.5  0.6 0.3 0.5"
          face="0 2 1  1 2 3  2 4 3  3 4 5  4 6 5  5 6 7">
      <bone body="b0" bindpos="-0.6 0 0.5" bindquat="1 0 0 0" vertid="0 1 2 3" vertweight="1 1 0.5 0.5"/>
      <bone body="b1" bindpos="-0.2 0 0.5" bindquat="1 0 0 0" vertid="2 3 4 5" vertweight="0.5 0.5 0.5 0.5"/>
      <bone body="b2" bindpos="0.2 0 0.5" bindquat="1 0 0 0" vertid="4 5 6 7" vertweight="0.5 0.5 1 1"/>
    </skin>
  </deformable>
</mujoco>

<!-- mesh.xml: a mesh given inline (a bipyramid, vertices and faces), and a
     height field filled by the driver (nrow x ncol elevation given inline). -->
<mujoco model="mesh">
  <visual>
    <quality shadowsize="1024"/>
  </visual>
  <asset>
    <mesh name="gem" vertex="0 0 0.35  0.3 0 0  0 0.3 0  -0.3 0 0  0 -0.3 0  0 0 -0.35"
          face="0 1 2  0 2 3  0 3 4  0 4 1  5 2 1  5 3 2  5 4 3  5 1 4"/>
    <hfield name="hills" nrow="9" ncol="9" size="1 1 0.3 0.05"
            elevation="0 0 0 0 0 0 0 0 0
                       0 1 2 2 1 0 0 1 0
                       0 2 4 5 3 1 1 2 1
                       0 2 5 8 5 2 2 3 1
                       0 1 3 5 4 2 3 4 2
                       0 0 1 2 2 2 4 6 3
                       0 1 1 1 2 3 5 8 4
                       0 0 1 1 1 2 3 4 2
                       0 0 0 0 0 0 0 0 0"/>
  </asset>
  <worldbody>
    <light pos="0.5 -0.5 3" dir="-0.2 0.2 -1" castshadow="true"/>
    <camera name="view" pos="0 -2.4 1.8" xyaxes="1 0 0 0 0.6 0.8"/>
    <geom name="terrain" type="hfield" hfield="hills" rgba="0.4 0.6 0.3 1"/>
    <geom name="gem" type="mesh" mesh="gem" pos="-0.4 -0.5 0.6" euler="20 10 30" rgba="0.8 0.2 0.6 1"/>
  </worldbody>
</mujoco>

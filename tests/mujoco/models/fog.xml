<!-- fog.xml: linear fog over a row of geoms that recede from the camera;
     two of them transparent, in front of opaque ones. -->
<mujoco model="fog">
  <visual>
    <quality shadowsize="1024"/>
    <map fogstart="0.3" fogend="1.2"/>  <!-- in units of the model's extent (4.75 m) -->
    <rgba fog="0.6 0.65 0.7 1"/>
  </visual>
  <worldbody>
    <light pos="0 -1 3" dir="0 0.3 -1" castshadow="false"/>
    <camera name="view" pos="0 -3 0.8" xyaxes="1 0 0 0 0.2 1"/>
    <geom name="floor" type="plane" size="3 6 0.1" rgba="0.5 0.5 0.5 1"/>
    <geom name="near" type="sphere" pos="-0.6 -1 0.3" size="0.25" rgba="0.9 0.2 0.2 1"/>
    <geom name="mid" type="box" pos="0 1 0.3" size="0.3 0.3 0.3" rgba="0.2 0.9 0.2 1"/>
    <geom name="far" type="cylinder" pos="0.6 3 0.4" size="0.3 0.4" rgba="0.2 0.2 0.9 1"/>
    <geom name="glass" type="box" pos="0 -0.5 0.4" size="0.5 0.02 0.4" rgba="0.3 0.6 1 0.4"/>
    <geom name="veil" type="ellipsoid" pos="0.6 0.5 0.4" size="0.3 0.2 0.35" rgba="1 1 0.2 0.5"/>
  </worldbody>
</mujoco>

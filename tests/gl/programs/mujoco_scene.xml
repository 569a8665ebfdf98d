<!-- Bodies on a textured plane under two lights, for mujoco_scene.c. -->
<mujoco model="vgpu-scene">
  <visual>
    <global offwidth="320" offheight="240"/>
    <!-- MuJoCo's default 4x multisampling of the offscreen buffer (mujoco_scene --offsamples 0
         renders single-sampled). -->
    <quality shadowsize="1024"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1=".2 .3 .4" rgb2=".5 .6 .7" width="64" height="64"/>
    <material name="grid" texture="grid" texrepeat="4 4" reflectance=".2"/>
  </asset>
  <worldbody>
    <light name="top" pos="0 0 3" dir="0 0 -1" castshadow="true"/>
    <light name="side" pos="2 -2 2" dir="-1 1 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 .1" material="grid"/>
    <body name="box" pos="-.5 0 .3">
      <freejoint/>
      <geom type="box" size=".2 .2 .2" rgba=".9 .3 .2 1"/>
    </body>
    <body name="ball" pos=".4 .2 .25">
      <freejoint/>
      <geom type="sphere" size=".25" rgba=".2 .6 .9 1"/>
    </body>
    <body name="capsule" pos="0 -.6 .15">
      <geom type="capsule" size=".1 .3" euler="0 90 0" rgba=".3 .8 .3 1"/>
    </body>
  </worldbody>
</mujoco>

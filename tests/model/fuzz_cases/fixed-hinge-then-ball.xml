<!-- Found by the fuzzing harness (tests/model/fuzz.rs): a hinge followed by a
     ball joint at the same point. The loader accepts it (every degree of
     freedom moves some mass), but the hinge's rotation is one the ball joint
     already has: the mass matrix is singular and aba() returns NaN at the
     neutral configuration. MuJoCo accepts the model too; this crate should
     refuse it (or the dynamics should stay finite). -->
<mujoco>
  <worldbody>
    <body name="a" pos="0 0 1">
      <joint name="hinge" axis="1 0 0"/>
      <joint name="ball" type="ball"/>
      <geom size="0.1"/>
    </body>
  </worldbody>
</mujoco>

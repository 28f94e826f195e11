<!-- Found by the fuzzing harness (tests/model/fuzz.rs): two hinges about the
     same axis through the same point in one body (here both the default axis
     0 0 1). Accepted; the two degrees of freedom move the body identically, so
     the mass matrix is singular and aba() returns non-finite accelerations at
     the neutral configuration. -->
<mujoco>
  <worldbody>
    <body name="a" pos="0 0 1">
      <joint name="first"/>
      <joint name="second"/>
      <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.05"/>
    </body>
  </worldbody>
</mujoco>

<!-- The sphere of scene.xml at about a million particles (D/dx = 25): the paper's 3D resolution.
     A benchmark of the threaded 3D code on one machine: 55 steps to 5.5 ms, their time per step,
     phase shares and peak memory (benchmarks/README.md, "A million particles"), and the finest
     point of the sphere's convergence series (README.md). -->
<ParameterList name="Scene">
  <Parameter name="Include" type="string" value="scene.xml"/>
  <Parameter name="Name" type="string" value="sphere_entry_million"/>
  <ParameterList name="Geometry">
    <Parameter name="Particle Spacing" type="double" value="0.001016"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <!-- 55 steps of 0.1 ms: the approach (3.9 ms) and through the deceleration peak (0.9 ms after
         contact). -->
    <Parameter name="End Time" type="double" value="0.0055"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/sphere_entry_million"/>
  </ParameterList>
</ParameterList>

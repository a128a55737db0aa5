<!-- A two-case study for ctest (verify:cylinder_entry-study): the paper's circle at D / dx = 10 for
     30 ms, and a case that must fail at set-up (a body thinner than the kernel support). -->
<ParameterList name="Study">
  <Parameter name="Output" type="string" value="entry_study"/>
  <ParameterList name="Sets">
    <Parameter name="spacing" type="string" value="Geometry/Particle Spacing=0.00254"/>
    <Parameter name="end" type="string" value="Time Stepping/End Time=0.03"/>
    <Parameter name="snapshots" type="string" value="Output/Snapshot Interval=0.01"/>
  </ParameterList>
  <ParameterList name="Cases">
    <ParameterList name="circle">
      <Parameter name="Scene" type="string" value="../../examples/cylinder_entry/circle.xml"/>
    </ParameterList>
    <ParameterList name="too_thin">
      <Parameter name="Scene" type="string" value="../../examples/cylinder_entry/circle.xml"/>
      <ParameterList name="Sets">
        <Parameter name="thin" type="string" value="Geometry/Blocks/Cylinder/Semi-Axes={0.002, 0.002}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>

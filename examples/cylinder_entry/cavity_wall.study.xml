<!-- The cavity wall of the density series (scripts/cavity_wall.py: its undulation and the water it
     sheds), which needs the particle snapshots: the study keeps only the histories. rho500 and the
     circle in paper_wide.study.xml's 12 D x 10 D tank, to 92 ms (past compare.py's window of 40-90 ms,
     before any seal): the same runs as that study's up to there, which rho2000's and rho4000's
     snapshots in it join. The circle at D / dx = 20 and 28 too, for the measure's spread over
     resolutions.
       /usr/bin/python3 scripts/study.py examples/cylinder_entry/cavity_wall.study.xml
     (12 100 s of steps in all on 2026-12-25, up to four cases sharing this machine's two cores). -->
<ParameterList name="Study">
  <Parameter name="Output" type="string" value="output/cylinder_entry/cavity_wall"/>
  <ParameterList name="Sets">
    <Parameter name="domain low" type="string" value="Domain/Lower Corner={-0.25, -0.28}"/>
    <Parameter name="domain high" type="string" value="Domain/Upper Corner={0.25, 0.65}"/>
    <Parameter name="water low" type="string" value="Geometry/Blocks/Water/Lower Corner={-0.1524, -0.254}"/>
    <Parameter name="water high" type="string" value="Geometry/Blocks/Water/Upper Corner={0.1524, 0.0}"/>
    <Parameter name="tank low" type="string" value="Geometry/Blocks/Tank/Lower Corner={-0.1524, -0.254}"/>
    <Parameter name="tank high" type="string" value="Geometry/Blocks/Tank/Upper Corner={0.1524, 0.6096}"/>
    <Parameter name="cavity low" type="string" value="Output/Cavity/Lower Corner={-0.1524, -0.254}"/>
    <Parameter name="cavity high" type="string" value="Output/Cavity/Upper Corner={0.1524, 0.3048}"/>
    <Parameter name="end" type="string" value="Time Stepping/End Time=0.092"/>
  </ParameterList>
  <ParameterList name="Cases">
    <ParameterList name="circle"><Parameter name="Scene" type="string" value="circle.xml"/></ParameterList>
    <ParameterList name="rho500"><Parameter name="Scene" type="string" value="rho500.xml"/></ParameterList>
  </ParameterList>
  <ParameterList name="Sweeps">
    <ParameterList name="circle">
      <Parameter name="Scene" type="string" value="circle.xml"/>
      <Parameter name="Parameter" type="string" value="Geometry/Particle Spacing"/>
      <Parameter name="Values" type="string" value="0.00127 0.000907142857"/>
      <Parameter name="Labels" type="string" value="D20 D28"/>
    </ParameterList>
  </ParameterList>
</ParameterList>

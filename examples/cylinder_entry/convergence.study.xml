<!-- The circle at three resolutions (a sweep of Geometry/Particle Spacing): D / dx = 20, 28 and 40. Compare probe peak
     pressure, penetration at 20 ms and seal time in summary.csv; and the tank's size: the circle in a
     tank 12 D wide and 10 D deep (tank_wide.xml) at D / dx = 20 and 40 (the study's base resolution), and
     one 16 D wide and 12 D deep (tank_wider.xml) at D / dx = 20. -->
<ParameterList name="Study">
  <Parameter name="Output" type="string" value="output/cylinder_entry/convergence"/>
  <ParameterList name="Sweeps">
    <ParameterList name="circle">
      <Parameter name="Scene" type="string" value="circle.xml"/>
      <Parameter name="Parameter" type="string" value="Geometry/Particle Spacing"/>
      <Parameter name="Values" type="string" value="0.00127 0.000907142857 0.000635"/>
      <Parameter name="Labels" type="string" value="D20 D28 D40"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Cases">
    <ParameterList name="wide_tank_D20">
      <Parameter name="Scene" type="string" value="tank_wide.xml"/>
      <ParameterList name="Sets">
        <Parameter name="spacing" type="string" value="Geometry/Particle Spacing=0.00127"/>
      </ParameterList>
    </ParameterList>
    <ParameterList name="wide_tank_D40">
      <Parameter name="Scene" type="string" value="tank_wide.xml"/>
    </ParameterList>
    <!-- The third tank, at D / dx = 20 to 0.15 s (past the seal): 3 times the base tank's water. -->
    <ParameterList name="wider_tank_D20">
      <Parameter name="Scene" type="string" value="tank_wider.xml"/>
      <ParameterList name="Sets">
        <Parameter name="spacing" type="string" value="Geometry/Particle Spacing=0.00127"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>

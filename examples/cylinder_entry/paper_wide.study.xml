<!-- The paper's water-entry study (paper.study.xml) in the tank 12 D wide and 10 D deep of
     tank_wide.xml: the tank-size check (README, "The tank") found that the base tank (8 D x 8 D)
     slows the entry from 20 ms on by more than the resolution changes it, and that this tank is
     within 0.4 % of one 16 D x 12 D in penetration up to 100 ms. The dense cases keep their deeper
     water (18 D here, 16 D in their scene files). Each case has 1.9 times the base scene's particles
     (the dense ones 1.65 times their deeper base tank's): about 22 core-hours for the nine cases
     besides the circle on this machine, so run it over several sittings; it resumes:
       /usr/bin/python3 scripts/study.py examples/cylinder_entry/paper_wide.study.xml
                        keep examples/cylinder_entry/results/D40_wide
     (keep with its two leading dashes). The circle here is the same run as convergence.study.xml's
     wide_tank_D40 (tank_wide.xml: the same scene and tank). -->
<ParameterList name="Study">
  <Parameter name="Output" type="string" value="output/cylinder_entry/study_wide"/>
  <ParameterList name="Sets">
    <Parameter name="domain low" type="string" value="Domain/Lower Corner={-0.25, -0.28}"/>
    <Parameter name="domain high" type="string" value="Domain/Upper Corner={0.25, 0.65}"/>
    <Parameter name="water low" type="string" value="Geometry/Blocks/Water/Lower Corner={-0.1524, -0.254}"/>
    <Parameter name="water high" type="string" value="Geometry/Blocks/Water/Upper Corner={0.1524, 0.0}"/>
    <Parameter name="tank low" type="string" value="Geometry/Blocks/Tank/Lower Corner={-0.1524, -0.254}"/>
    <Parameter name="tank high" type="string" value="Geometry/Blocks/Tank/Upper Corner={0.1524, 0.6096}"/>
    <Parameter name="cavity low" type="string" value="Output/Cavity/Lower Corner={-0.1524, -0.254}"/>
    <Parameter name="cavity high" type="string" value="Output/Cavity/Upper Corner={0.1524, 0.3048}"/>
  </ParameterList>
  <!-- deep: the dense cases' water, 18 D deep (their scene files' is 16 D) -->
  <ParameterList name="Set Groups">
    <ParameterList name="deep">
      <Parameter name="domain low" type="string" value="Domain/Lower Corner={-0.25, -0.49}"/>
      <Parameter name="water low" type="string" value="Geometry/Blocks/Water/Lower Corner={-0.1524, -0.4572}"/>
      <Parameter name="tank low" type="string" value="Geometry/Blocks/Tank/Lower Corner={-0.1524, -0.4572}"/>
      <Parameter name="cavity low" type="string" value="Output/Cavity/Lower Corner={-0.1524, -0.4572}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Cases">
    <ParameterList name="circle"><Parameter name="Scene" type="string" value="circle.xml"/></ParameterList>
    <ParameterList name="ar0.5"><Parameter name="Scene" type="string" value="ar05.xml"/></ParameterList>
    <ParameterList name="ar0.8"><Parameter name="Scene" type="string" value="ar08.xml"/></ParameterList>
    <ParameterList name="ar1.2"><Parameter name="Scene" type="string" value="ar12.xml"/></ParameterList>
    <ParameterList name="ar1.5"><Parameter name="Scene" type="string" value="ar15.xml"/></ParameterList>
    <ParameterList name="spin157"><Parameter name="Scene" type="string" value="spin157.xml"/></ParameterList>
    <ParameterList name="spin200"><Parameter name="Scene" type="string" value="spin200.xml"/></ParameterList>
    <ParameterList name="rho500"><Parameter name="Scene" type="string" value="rho500.xml"/></ParameterList>
    <ParameterList name="rho2000">
      <Parameter name="Scene" type="string" value="rho2000.xml"/>
      <Parameter name="Uses" type="string" value="deep"/>
    </ParameterList>
    <ParameterList name="rho4000">
      <Parameter name="Scene" type="string" value="rho4000.xml"/>
      <Parameter name="Uses" type="string" value="deep"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Groups">
    <ParameterList name="shapes"><Parameter name="Cases" type="string" value="ar0.5 ar0.8 circle ar1.2 ar1.5"/></ParameterList>
    <ParameterList name="spin"><Parameter name="Cases" type="string" value="circle spin157 spin200"/></ParameterList>
    <ParameterList name="density"><Parameter name="Cases" type="string" value="rho500 circle rho2000 rho4000"/></ParameterList>
  </ParameterList>
</ParameterList>

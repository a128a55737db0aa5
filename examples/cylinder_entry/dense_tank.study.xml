<!-- The tank-size check for the dense cases (README, "The dense cases' tank"): rho4000, the body that goes deepest
     (12 D by 0.25 s), at D / dx = 20 in three tanks, as the circle's check in convergence.study.xml:
       rho4000_D20        its own scene, 8 D wide and 16 D deep (rho4000.xml);
       rho4000_wide_D20   12 D x 18 D, the tank of paper_wide.study.xml's dense cases;
       rho4000_wider_D20  16 D x 20 D, the reference.
     The resolution's yardstick is rho4000 at D / dx = 20 against the study's D / dx = 40 in the
     same tank (results/D40_hexagonal). Then rho2000 and rho500 in both tanks (below). About
     4.3 core-hours; the largest first, so that two jobs finish together:
       /usr/bin/python3 scripts/study.py examples/cylinder_entry/dense_tank.study.xml jobs 2 threads 1
     (jobs and threads with their two leading dashes). -->
<ParameterList name="Study">
  <Parameter name="Output" type="string" value="output/cylinder_entry/dense_tank"/>
  <ParameterList name="Sets">
    <Parameter name="spacing" type="string" value="Geometry/Particle Spacing=0.00127"/>
  </ParameterList>
  <!-- The tanks, width x depth in D (the scene files' own: 8 x 16 for rho4000 and rho2000, 8 x 8 for rho500) -->
  <ParameterList name="Set Groups">
    <ParameterList name="tank_16x20">
      <Parameter name="domain low" type="string" value="Domain/Lower Corner={-0.3, -0.54}"/>
      <Parameter name="domain high" type="string" value="Domain/Upper Corner={0.3, 0.65}"/>
      <Parameter name="water low" type="string" value="Geometry/Blocks/Water/Lower Corner={-0.2032, -0.508}"/>
      <Parameter name="water high" type="string" value="Geometry/Blocks/Water/Upper Corner={0.2032, 0.0}"/>
      <Parameter name="tank low" type="string" value="Geometry/Blocks/Tank/Lower Corner={-0.2032, -0.508}"/>
      <Parameter name="tank high" type="string" value="Geometry/Blocks/Tank/Upper Corner={0.2032, 0.6096}"/>
      <Parameter name="cavity low" type="string" value="Output/Cavity/Lower Corner={-0.2032, -0.508}"/>
      <Parameter name="cavity high" type="string" value="Output/Cavity/Upper Corner={0.2032, 0.3048}"/>
    </ParameterList>
    <ParameterList name="tank_12x18">
      <Parameter name="domain low" type="string" value="Domain/Lower Corner={-0.25, -0.49}"/>
      <Parameter name="domain high" type="string" value="Domain/Upper Corner={0.25, 0.65}"/>
      <Parameter name="water low" type="string" value="Geometry/Blocks/Water/Lower Corner={-0.1524, -0.4572}"/>
      <Parameter name="water high" type="string" value="Geometry/Blocks/Water/Upper Corner={0.1524, 0.0}"/>
      <Parameter name="tank low" type="string" value="Geometry/Blocks/Tank/Lower Corner={-0.1524, -0.4572}"/>
      <Parameter name="tank high" type="string" value="Geometry/Blocks/Tank/Upper Corner={0.1524, 0.6096}"/>
      <Parameter name="cavity low" type="string" value="Output/Cavity/Lower Corner={-0.1524, -0.4572}"/>
      <Parameter name="cavity high" type="string" value="Output/Cavity/Upper Corner={0.1524, 0.3048}"/>
    </ParameterList>
    <ParameterList name="tank_12x10">
      <Parameter name="domain low" type="string" value="Domain/Lower Corner={-0.25, -0.28}"/>
      <Parameter name="domain high" type="string" value="Domain/Upper Corner={0.25, 0.65}"/>
      <Parameter name="water low" type="string" value="Geometry/Blocks/Water/Lower Corner={-0.1524, -0.254}"/>
      <Parameter name="water high" type="string" value="Geometry/Blocks/Water/Upper Corner={0.1524, 0.0}"/>
      <Parameter name="tank low" type="string" value="Geometry/Blocks/Tank/Lower Corner={-0.1524, -0.254}"/>
      <Parameter name="tank high" type="string" value="Geometry/Blocks/Tank/Upper Corner={0.1524, 0.6096}"/>
      <Parameter name="cavity low" type="string" value="Output/Cavity/Lower Corner={-0.1524, -0.254}"/>
      <Parameter name="cavity high" type="string" value="Output/Cavity/Upper Corner={0.1524, 0.3048}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Cases">
    <ParameterList name="rho4000_wider_D20">
      <Parameter name="Scene" type="string" value="rho4000.xml"/>
      <Parameter name="Uses" type="string" value="tank_16x20"/>
    </ParameterList>
    <ParameterList name="rho4000_D20">
      <Parameter name="Scene" type="string" value="rho4000.xml"/>
    </ParameterList>
    <ParameterList name="rho4000_wide_D20">
      <Parameter name="Scene" type="string" value="rho4000.xml"/>
      <Parameter name="Uses" type="string" value="tank_12x18"/>
    </ParameterList>
    <!-- The density statement at D / dx = 20 in both tanks (with the circle's convergence.study.xml
         runs circle_D20 and wide_tank_D20): rho2000 in 12 D x 18 D and its own 8 D x 16 D, rho500 in
         12 D x 10 D and its own 8 D x 8 D. -->
    <ParameterList name="rho2000_wide_D20">
      <Parameter name="Scene" type="string" value="rho2000.xml"/>
      <Parameter name="Uses" type="string" value="tank_12x18"/>
    </ParameterList>
    <ParameterList name="rho2000_D20">
      <Parameter name="Scene" type="string" value="rho2000.xml"/>
    </ParameterList>
    <ParameterList name="rho500_wide_D20">
      <Parameter name="Scene" type="string" value="rho500.xml"/>
      <Parameter name="Uses" type="string" value="tank_12x10"/>
    </ParameterList>
    <ParameterList name="rho500_D20">
      <Parameter name="Scene" type="string" value="rho500.xml"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Groups">
    <ParameterList name="rho4000_tanks"><Parameter name="Cases" type="string" value="rho4000_D20 rho4000_wide_D20 rho4000_wider_D20"/></ParameterList>
    <ParameterList name="density_base"><Parameter name="Cases" type="string" value="rho500_D20 rho2000_D20 rho4000_D20"/></ParameterList>
    <ParameterList name="density_wide"><Parameter name="Cases" type="string" value="rho500_wide_D20 rho2000_wide_D20 rho4000_wide_D20"/></ParameterList>
  </ParameterList>
</ParameterList>

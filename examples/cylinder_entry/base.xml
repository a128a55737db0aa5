<!-- The base scene of the paper's water-entry study (Nair & Tomar 2016, section 4): a cylinder of
     D = 1 in (0.0254 m) enters still water at V0 = 2.30 m/s at first contact (Fr = V0 / sqrt(gD) =
     4.6), no constraint on any degree of freedom. The undisturbed surface is y = 0, the cylinder
     starts touching it. Every case (circle.xml, ar*.xml, spin*.xml, rho*.xml) includes this file and
     changes only what the case is about; paper.study.xml lists them for scripts/study.py.
     Tank 8 D x 8 D: the impact, jets and seal time do not feel its walls beyond the resolution's
     spread, the late entry does (tank_wide.xml, 12 D x 10 D, at D / dx = 20: the speed up to 4.6 %
     faster from 40 ms on, the penetration up to 2.5 % deeper: README).
     D / dx = 40 (dx = 0.635 mm): about 103 000 particles. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="cylinder_entry"/>
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="2"/>
    <!-- Room beside the tank; its lid keeps the splash in (a particle that leaves the domain stops the run). -->
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.2, -0.23}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.2, 0.65}"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Density" type="double" value="1000.0"/>
    <Parameter name="Viscosity" type="double" value="1.0e-3"/>
    <Parameter name="Gravity" type="Array(double)" value="{0.0, -9.81}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <Parameter name="Particle Spacing" type="double" value="0.000635"/>
    <!-- The lattice and kernel that keep water at rest (examples/hydrostatic_tank: the square lattice
         slides along walls). On the square lattice with Wendland C2 at h = 1.5 dx the rows along the
         bottom slid after the impact (at D/40 their mean |u_x| 0.4, 5.0, 11, 22, 32 mm/s at 5, 10, 15,
         20, 25 ms) and spin157 blew up from the bottom row at 65 ms; hexagonal with C4 at h = 2 dx:
         0.4, 0.7, 0.9, 1.0, 1.1 mm/s, the order of the entry's dipole flow there (README, wall_sliding.py). -->
    <Parameter name="Lattice" type="string" value="Hexagonal"/>
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Kind" type="string" value="Fluid"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{-0.1016, -0.2032}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.1016, 0.0}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Kind" type="string" value="Wall"/>
        <!-- Closed 24 D (0.6096 m) above the water: at D/40 a drop of the circle's splash flew over
             side walls 12 D high at t = 0.22 s and out of the domain; the lid is far above anything
             the entry does (the water reaches 0.55 m at most), there only to keep the spray in. -->
        <Parameter name="Lower Corner" type="Array(double)" value="{-0.1016, -0.2032}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.1016, 0.6096}"/>
        <Parameter name="Layers" type="int" value="4"/>
        <Parameter name="Walled Faces" type="string" value="left right bottom top"/>
      </ParameterList>
      <ParameterList name="Cylinder">
        <Parameter name="Kind" type="string" value="Body"/>
        <Parameter name="Shape" type="string" value="Ellipsoid"/>
        <Parameter name="Centre" type="Array(double)" value="{0.0, 0.0127}"/>
        <Parameter name="Semi-Axes" type="Array(double)" value="{0.0127, 0.0127}"/>
        <Parameter name="Density" type="double" value="1000.0"/>
        <Parameter name="Initial Velocity" type="Array(double)" value="{0.0, -2.30}"/>
        <Parameter name="Layout" type="string" value="Conforming"/>
        <!-- The paper's body particles: a high viscosity, so the surface drags the water (no slip). -->
        <Parameter name="Viscosity Factor" type="double" value="100.0"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Kernel">
    <Parameter name="Type" type="string" value="Wendland C4"/>
    <!-- support 2 h = 4 dx: the tank's 4 wall layers -->
    <Parameter name="Smoothing Length Factor" type="double" value="2.0"/>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Body Force, Viscosity, Free Surface, Pressure Projection, Walls, Shifting"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <!-- The circle seals near 0.1 s; the water above the seal reaches the surface (the post-seal
         jet) after 0.15 s. -->
    <Parameter name="End Time" type="double" value="0.25"/>
    <Parameter name="Mode" type="string" value="Adaptive"/>
    <Parameter name="CFL Factor" type="double" value="0.2"/>
    <Parameter name="Maximum Time Step" type="double" value="1.0e-4"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <!-- CG + MueLu. CG broke down near the seal (the wide tank at D/20, step 972) while MueLu smoothed
         with Chebyshev, whose V-cycle can be indefinite; with the preset's symmetric Gauss-Seidel the
         same run passes the seal with CG alone (README). A step CG still cannot solve is solved
         again by GMRES + MueLu and reported. -->
    <Parameter name="Include" type="string" value="cg-muelu.xml"/>
    <Parameter name="On Failure" type="string" value="Fallback"/>
    <ParameterList name="Fallback">
      <Parameter name="Include" type="string" value="cg-muelu.xml"/>
      <Parameter name="Solver Type" type="string" value="GMRES"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/cylinder_entry"/>
    <Parameter name="Snapshot Interval" type="double" value="0.005"/>
    <!-- cavity.csv every 5 steps over the tank's inside (core/Cavity.hpp); the surface is y = 0. -->
    <ParameterList name="Cavity">
      <Parameter name="Every Steps" type="int" value="5"/>
      <Parameter name="Surface Level" type="double" value="0.0"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-0.1016, -0.2032}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0.1016, 0.3048}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>

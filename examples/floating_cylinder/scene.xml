<!-- A floating cylinder: D = 0.1 m, density 500 kg/m^3, in water 0.2 m deep in a tank 0.6 m wide.
     Archimedes puts its centre on the water level (half of it submerged). The pool and the body
     settle together for 3 s (the body free, damped like the water), then from rest at t = 0 it must
     stay there for 5 s: draft within 2 % of D, speed below 1e-3 sqrt(g D) = 0.99 mm/s (compare.py). -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="floating_cylinder"/>
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="2"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.05, -0.05}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.65, 0.45}"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Density" type="double" value="1000.0"/>
    <Parameter name="Viscosity" type="double" value="1.0e-3"/>
    <Parameter name="Gravity" type="Array(double)" value="{0.0, -9.81}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <!-- D / dx = 20 -->
    <Parameter name="Particle Spacing" type="double" value="0.005"/>
    <!-- The quiet-pool recipe of examples/hydrostatic_tank: hexagonal lattice, Wendland C4 at
         h = 2 dx (4 wall layers), extrapolated walls, density relaxation. -->
    <Parameter name="Lattice" type="string" value="Hexagonal"/>
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Kind" type="string" value="Fluid"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.6, 0.2}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Kind" type="string" value="Wall"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.6, 0.3}"/>
        <Parameter name="Layers" type="int" value="4"/>
        <Parameter name="Walled Faces" type="string" value="left right bottom"/>
      </ParameterList>
      <ParameterList name="Cylinder">
        <Parameter name="Kind" type="string" value="Body"/>
        <Parameter name="Shape" type="string" value="Ellipsoid"/>
        <Parameter name="Centre" type="Array(double)" value="{0.3, 0.2}"/>
        <Parameter name="Semi-Axes" type="Array(double)" value="{0.05, 0.05}"/>
        <Parameter name="Density" type="double" value="500.0"/>
        <Parameter name="Layout" type="string" value="Conforming"/>
        <!-- It settles with the pool into its discrete equilibrium (released from Archimedes' exact
             draft it heaved at 1.3e-3 sqrt(g D): README). -->
        <Parameter name="Settling" type="string" value="Free"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Kernel">
    <Parameter name="Type" type="string" value="Wendland C4"/>
    <Parameter name="Smoothing Length Factor" type="double" value="2.0"/>
  </ParameterList>
  <ParameterList name="Pressure">
    <Parameter name="Wall Pressure" type="string" value="Extrapolated"/>
    <Parameter name="Surface Gradient Form" type="string" value="Symmetric"/>
    <Parameter name="Density Relaxation" type="double" value="0.01"/>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Body Force, Viscosity, Free Surface, Pressure Projection, Walls"/>
    <ParameterList name="Body Force">
      <Parameter name="Ramp Time" type="double" value="0.2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <Parameter name="End Time" type="double" value="5.0"/>
    <Parameter name="Mode" type="string" value="Adaptive"/>
    <Parameter name="Maximum Time Step" type="double" value="1.0e-3"/>
    <Parameter name="Settling Time" type="double" value="3.0"/>
    <Parameter name="Settling Damping Time" type="double" value="0.1"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <Parameter name="Include" type="string" value="bicgstab-ilut.xml"/>
    <Parameter name="Preconditioner Reuse" type="int" value="10"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/floating_cylinder"/>
    <Parameter name="Snapshot Interval" type="double" value="0.5"/>
  </ParameterList>
</ParameterList>

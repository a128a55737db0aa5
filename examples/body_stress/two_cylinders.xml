<!-- Stress case: two half-buoyant cylinders (D = 0.11 m, density 500) entering side by side,
     0.13 m apart between their surfaces, at 2.955 and 2.5 m/s: their splashes and cavities
     interact; they must not leak, blow up or overlap (contact). -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="two_cylinders"/>
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="2"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.3, -0.05}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{1.3, 1.2}"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Density" type="double" value="1000.0"/>
    <Parameter name="Viscosity" type="double" value="1.0e-3"/>
    <Parameter name="Gravity" type="Array(double)" value="{0.0, -9.81}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <!-- D / dx = 22 -->
    <Parameter name="Particle Spacing" type="double" value="0.005"/>
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Kind" type="string" value="Fluid"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{1.0, 0.3}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Kind" type="string" value="Wall"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{1.0, 0.6}"/>
        <Parameter name="Layers" type="int" value="3"/>
        <Parameter name="Walled Faces" type="string" value="left right bottom"/>
      </ParameterList>
      <ParameterList name="Left">
        <Parameter name="Kind" type="string" value="Body"/>
        <Parameter name="Shape" type="string" value="Ellipsoid"/>
        <Parameter name="Centre" type="Array(double)" value="{0.38, 0.355}"/>
        <Parameter name="Semi-Axes" type="Array(double)" value="{0.055, 0.055}"/>
        <Parameter name="Density" type="double" value="500.0"/>
        <Parameter name="Initial Velocity" type="Array(double)" value="{0.0, -2.955}"/>
        <Parameter name="Layout" type="string" value="Conforming"/>
      </ParameterList>
      <ParameterList name="Right">
        <Parameter name="Kind" type="string" value="Body"/>
        <Parameter name="Shape" type="string" value="Ellipsoid"/>
        <Parameter name="Centre" type="Array(double)" value="{0.62, 0.355}"/>
        <Parameter name="Semi-Axes" type="Array(double)" value="{0.055, 0.055}"/>
        <Parameter name="Density" type="double" value="500.0"/>
        <Parameter name="Initial Velocity" type="Array(double)" value="{0.0, -2.5}"/>
        <Parameter name="Layout" type="string" value="Conforming"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Body Force, Viscosity, Free Surface, Pressure Projection, Walls, Shifting"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <Parameter name="End Time" type="double" value="0.25"/>
    <Parameter name="Mode" type="string" value="Adaptive"/>
    <Parameter name="CFL Factor" type="double" value="0.2"/>
    <Parameter name="Maximum Time Step" type="double" value="5.0e-4"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <Parameter name="Include" type="string" value="cg-muelu.xml"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/two_cylinders"/>
    <Parameter name="Snapshot Interval" type="double" value="0.01"/>
  </ParameterList>
</ParameterList>

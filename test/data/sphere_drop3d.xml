<!-- 3D: a sphere (D = 0.08 m, density 500) dropped at 1 m/s into the small tank of tank3d.xml and
     spinning about a tilted axis: the 3D body path end to end (RigidBody.SphereEntersWaterIn3D). -->
<ParameterList name="Scene">
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="3"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.1, -0.1, -0.1}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.3, 0.3, 0.4}"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Gravity" type="Array(double)" value="{0.0, 0.0, -9.81}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <Parameter name="Particle Spacing" type="double" value="0.01"/>
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.2, 0.2, 0.12}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Kind" type="string" value="Wall"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.2, 0.2, 0.25}"/>
        <Parameter name="Walled Faces" type="string" value="left right front back bottom"/>
      </ParameterList>
      <ParameterList name="Sphere">
        <Parameter name="Kind" type="string" value="Body"/>
        <Parameter name="Shape" type="string" value="Ellipsoid"/>
        <Parameter name="Centre" type="Array(double)" value="{0.1, 0.1, 0.165}"/>
        <Parameter name="Semi-Axes" type="Array(double)" value="{0.04, 0.04, 0.04}"/>
        <Parameter name="Density" type="double" value="500.0"/>
        <Parameter name="Initial Velocity" type="Array(double)" value="{0.0, 0.0, -1.0}"/>
        <Parameter name="Initial Angular Velocity" type="Array(double)" value="{3.0, 0.0, 4.0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Body Force, Viscosity, Free Surface, Pressure Projection, Walls"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <Parameter name="End Time" type="double" value="0.06"/>
    <Parameter name="Maximum Time Step" type="double" value="1.0e-3"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <Parameter name="Include" type="string" value="cg-chebyshev.xml"/>
  </ParameterList>
</ParameterList>

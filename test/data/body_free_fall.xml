<!-- A circular body thrown and spinning in the air, far from a small drop: the body must follow
     X0 + V0 t + g t^2 / 2 and turn at a constant rate (RigidBody.FreeFlightIsExact). -->
<ParameterList name="Scene">
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="2"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{-1.0, -1.0}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{1.0, 1.0}"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Gravity" type="Array(double)" value="{0.0, -9.81}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <Parameter name="Particle Spacing" type="double" value="0.02"/>
    <ParameterList name="Blocks">
      <ParameterList name="Drop">
        <Parameter name="Kind" type="string" value="Fluid"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.6, 0.6}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.7, 0.7}"/>
      </ParameterList>
      <ParameterList name="Ball">
        <Parameter name="Kind" type="string" value="Body"/>
        <Parameter name="Shape" type="string" value="Ellipsoid"/>
        <Parameter name="Centre" type="Array(double)" value="{-0.5, -0.2}"/>
        <Parameter name="Semi-Axes" type="Array(double)" value="{0.1, 0.1}"/>
        <Parameter name="Density" type="double" value="300.0"/>
        <Parameter name="Initial Velocity" type="Array(double)" value="{1.0, 2.0}"/>
        <Parameter name="Initial Angular Velocity" type="Array(double)" value="{5.0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Body Force, Free Surface, Pressure Projection"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <Parameter name="End Time" type="double" value="0.1"/>
    <Parameter name="Mode" type="string" value="Fixed"/>
    <Parameter name="Time Step" type="double" value="1.0e-3"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <Parameter name="Include" type="string" value="cg-chebyshev.xml"/>
  </ParameterList>
</ParameterList>

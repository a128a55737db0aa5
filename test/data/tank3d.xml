<!-- A small 3D tank (water 0.2 m cube, 3 wall layers, open top): exercises the 3D step end to end. -->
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
    <Parameter name="Particle Spacing" type="double" value="0.02"/>
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.2, 0.2, 0.2}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Kind" type="string" value="Wall"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.2, 0.2, 0.3}"/>
        <Parameter name="Walled Faces" type="string" value="left right front back bottom"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Body Force, Viscosity, Free Surface, Pressure Projection, Walls, Shifting"/>
    <ParameterList name="Body Force">
      <Parameter name="Ramp Time" type="double" value="0.05"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Pressure">
    <Parameter name="Wall Pressure" type="string" value="Extrapolated"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <Parameter name="End Time" type="double" value="0.1"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshot Interval" type="double" value="0.05"/>
  </ParameterList>
</ParameterList>

<!-- The 3D speed and memory benchmark (benchmarks/speed.py): water 0.6 x 0.6 x 0.5 m at rest in a
     box tank (3 wall layers, open top), dx = 0.01 m: 180 000 fluid and about 58 000 wall particles,
     CG + MueLu. speed.py runs a few steps and reads the time per step, its phases and the peak
     resident memory. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="tank3d"/>
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="3"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.05, -0.05, -0.05}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.65, 0.65, 0.8}"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Gravity" type="Array(double)" value="{0.0, 0.0, -9.81}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <Parameter name="Particle Spacing" type="double" value="0.01"/>
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.6, 0.6, 0.5}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Kind" type="string" value="Wall"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.6, 0.6, 0.7}"/>
        <Parameter name="Walled Faces" type="string" value="left right front back bottom"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Body Force, Viscosity, Free Surface, Pressure Projection, Walls, Shifting"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <Parameter name="End Time" type="double" value="1.0"/>
    <Parameter name="Maximum Steps" type="int" value="5"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <Parameter name="Include" type="string" value="cg-muelu-chebyshev.xml"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/benchmarks/tank3d"/>
    <Parameter name="Snapshot Interval" type="double" value="10.0"/>
  </ParameterList>
</ParameterList>

<!-- Plane Poiseuille flow (Morris et al. 1997): a channel of width H = 1 mm between fixed walls,
     periodic along x, driven by a body force F = 2e-4 m/s^2; nu = 1e-6 m^2/s. Steady profile
     u(y) = F y (H - y) / (2 nu), u_max = 2.5e-5 m/s; compare.py checks it within 1 %. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="poiseuille"/>
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="2"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{0.0, -0.0003}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.001, 0.0013}"/>
    <Parameter name="Periodic" type="string" value="x"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Density" type="double" value="1000.0"/>
    <Parameter name="Viscosity" type="double" value="1.0e-3"/>
    <Parameter name="Gravity" type="Array(double)" value="{2.0e-4, 0.0}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <Parameter name="Particle Spacing" type="double" value="5.0e-5"/>
    <ParameterList name="Blocks">
      <ParameterList name="Channel">
        <Parameter name="Kind" type="string" value="Fluid"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.001, 0.001}"/>
      </ParameterList>
      <ParameterList name="Plates">
        <Parameter name="Kind" type="string" value="Wall"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.001, 0.001}"/>
        <Parameter name="Layers" type="int" value="3"/>
        <Parameter name="Walled Faces" type="string" value="bottom top"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Body Force, Viscosity, Pressure Projection, Walls"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <Parameter name="End Time" type="double" value="1.0"/>
    <Parameter name="Mode" type="string" value="Adaptive"/>
    <Parameter name="Maximum Time Step" type="double" value="1.0e-3"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <Parameter name="Include" type="string" value="bicgstab-ilut.xml"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/poiseuille"/>
    <Parameter name="Snapshot Interval" type="double" value="0.1"/>
  </ParameterList>
</ParameterList>

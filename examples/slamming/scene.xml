<!-- Early water impact of a circular cylinder at constant speed (Motion = Prescribed): D = 0.1 m
     enters still water 0.3 m deep at V = 2 m/s (its lowest point on the surface at t = 0).
     compare.py turns the fluid force into the slamming coefficient Cs = F / (0.5 rho V^2 D) against
     the penetration h/D and compares it with von Karman (pi), Wagner (2 pi) and the empirical fit of
     Campbell & Weynberg (1980). -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="slamming"/>
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="2"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.05, -0.05}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.85, 0.6}"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Density" type="double" value="1000.0"/>
    <Parameter name="Viscosity" type="double" value="1.0e-3"/>
    <Parameter name="Gravity" type="Array(double)" value="{0.0, -9.81}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <!-- D / dx = 40 -->
    <Parameter name="Particle Spacing" type="double" value="0.0025"/>
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Kind" type="string" value="Fluid"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.8, 0.3}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Kind" type="string" value="Wall"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.8, 0.4}"/>
        <Parameter name="Layers" type="int" value="3"/>
        <Parameter name="Walled Faces" type="string" value="left right bottom"/>
      </ParameterList>
      <ParameterList name="Cylinder">
        <Parameter name="Kind" type="string" value="Body"/>
        <Parameter name="Shape" type="string" value="Ellipsoid"/>
        <Parameter name="Centre" type="Array(double)" value="{0.4, 0.35}"/>
        <Parameter name="Semi-Axes" type="Array(double)" value="{0.05, 0.05}"/>
        <Parameter name="Motion" type="string" value="Prescribed"/>
        <Parameter name="Initial Velocity" type="Array(double)" value="{0.0, -2.0}"/>
        <Parameter name="Layout" type="string" value="Conforming"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Body Force, Viscosity, Free Surface, Pressure Projection, Walls, Shifting"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <!-- h / D = 0.3 at t = 0.015 s -->
    <Parameter name="End Time" type="double" value="0.015"/>
    <Parameter name="Mode" type="string" value="Adaptive"/>
    <Parameter name="CFL Factor" type="double" value="0.2"/>
    <Parameter name="Maximum Time Step" type="double" value="1.0e-4"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <Parameter name="Include" type="string" value="cg-muelu.xml"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/slamming"/>
    <Parameter name="Snapshot Interval" type="double" value="0.0025"/>
  </ParameterList>
</ParameterList>

<!-- Stress case: a light box (density 200 kg/m^3, 0.1 m x 0.05 m, tilted by 10 degrees) released
     at rest under water 0.3 m deep: it rises, breaks the surface and floats. It must run to its end
     without a blow-up, a leak or a solver failure (benchmarks/bodies.py). -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="light_box"/>
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="2"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.05, -0.05}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.65, 0.8}"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Density" type="double" value="1000.0"/>
    <Parameter name="Viscosity" type="double" value="1.0e-3"/>
    <Parameter name="Gravity" type="Array(double)" value="{0.0, -9.81}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <Parameter name="Particle Spacing" type="double" value="0.005"/>
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Kind" type="string" value="Fluid"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.6, 0.3}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Kind" type="string" value="Wall"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.6, 0.5}"/>
        <Parameter name="Layers" type="int" value="3"/>
        <Parameter name="Walled Faces" type="string" value="left right bottom"/>
      </ParameterList>
      <ParameterList name="Box">
        <Parameter name="Kind" type="string" value="Body"/>
        <Parameter name="Shape" type="string" value="Box"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.25, 0.125}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.35, 0.175}"/>
        <Parameter name="Orientation" type="Array(double)" value="{10.0}"/>
        <Parameter name="Density" type="double" value="200.0"/>
        <Parameter name="Layout" type="string" value="Conforming"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Body Force, Viscosity, Free Surface, Pressure Projection, Walls, Shifting"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <Parameter name="End Time" type="double" value="0.6"/>
    <Parameter name="Mode" type="string" value="Adaptive"/>
    <Parameter name="Maximum Time Step" type="double" value="5.0e-4"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <Parameter name="Include" type="string" value="cg-muelu.xml"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/light_box"/>
    <Parameter name="Snapshot Interval" type="double" value="0.05"/>
  </ParameterList>
</ParameterList>

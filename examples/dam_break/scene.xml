<!-- Dam break (Koshizuka & Oka 1996): a water column L = 0.146 m wide and 2L high released in a
     tank 4L wide. Compare the surge front x_front/L against T = t sqrt(2g/L) up to T = 3
     (t = 0.3 s is T = 3.5, just after the surge reaches the far wall). -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="dam_break"/>
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="2"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.05, -0.05}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.634, 1.0}"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Density" type="double" value="1000.0"/>
    <Parameter name="Viscosity" type="double" value="1.0e-3"/>
    <Parameter name="Gravity" type="Array(double)" value="{0.0, -9.81}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <Parameter name="Particle Spacing" type="double" value="0.00365"/>
    <ParameterList name="Blocks">
      <ParameterList name="Column">
        <Parameter name="Kind" type="string" value="Fluid"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.146, 0.292}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Kind" type="string" value="Wall"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.584, 0.584}"/>
        <Parameter name="Layers" type="int" value="3"/>
        <Parameter name="Walled Faces" type="string" value="left right bottom"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Body Force, Viscosity, Free Surface, Pressure Projection, Walls, Shifting"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <Parameter name="End Time" type="double" value="0.3"/>
    <Parameter name="Mode" type="string" value="Adaptive"/>
    <Parameter name="CFL Factor" type="double" value="0.2"/>
    <Parameter name="Maximum Time Step" type="double" value="5.0e-4"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <Parameter name="Include" type="string" value="cg-muelu.xml"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/dam_break"/>
    <Parameter name="Snapshot Interval" type="double" value="0.02"/>
  </ParameterList>
</ParameterList>

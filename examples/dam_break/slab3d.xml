<!-- The dam break in 3D: the scene.xml column as a slab 8 spacings deep, periodic across its depth
     (z), gravity along -y, so the flow is the 2D one computed by the 3D code (neighbour search,
     kernels, free surface, walls, shifting and solver in 3D). compare.py reads it unchanged (x along
     the floor, y up); its front is compared with the 2D scene's at the same spacing in README.md.
     dx = L/20 (0.0073 m): about 10 000 particles. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="dam_break_slab3d"/>
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="3"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.05, -0.05, 0.0}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.634, 1.0, 0.0584}"/>
    <Parameter name="Periodic" type="string" value="z"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Density" type="double" value="1000.0"/>
    <Parameter name="Viscosity" type="double" value="1.0e-3"/>
    <Parameter name="Gravity" type="Array(double)" value="{0.0, -9.81, 0.0}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <Parameter name="Particle Spacing" type="double" value="0.0073"/>
    <ParameterList name="Blocks">
      <ParameterList name="Column">
        <Parameter name="Kind" type="string" value="Fluid"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.146, 0.292, 0.0584}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Kind" type="string" value="Wall"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.584, 0.584, 0.0584}"/>
        <Parameter name="Layers" type="int" value="3"/>
        <!-- x-, x+ and the floor y- ("front" in 3D); z is periodic. -->
        <Parameter name="Walled Faces" type="string" value="left right front"/>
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
    <Parameter name="Include" type="string" value="cg-muelu-chebyshev.xml"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/dam_break_slab3d"/>
    <Parameter name="Snapshot Interval" type="double" value="0.02"/>
  </ParameterList>
</ParameterList>

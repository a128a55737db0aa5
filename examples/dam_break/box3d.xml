<!-- The dam break in a closed 3D box: the scene.xml column, L = 0.146 m deep (z) between two walls
     across its depth, gravity along -y. The flow is 2D away from the z walls, whose viscous drag is
     the only thing that makes it 3D; compare_slab3d.py compares its front with the 2D scene's at the
     same spacing (README.md). dx = L/20 (0.0073 m): about 30 000 particles. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="dam_break_box3d"/>
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="3"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.05, -0.05, -0.05}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.634, 1.0, 0.196}"/>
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
        <Parameter name="Upper Corner" type="Array(double)" value="{0.146, 0.292, 0.146}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Kind" type="string" value="Wall"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.584, 0.584, 0.146}"/>
        <Parameter name="Layers" type="int" value="3"/>
        <!-- x-, x+, the floor y- ("front" in 3D) and both z faces ("bottom", "top"). -->
        <Parameter name="Walled Faces" type="string" value="left right front bottom top"/>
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
    <Parameter name="Directory" type="string" value="output/dam_break_box3d"/>
    <Parameter name="Snapshot Interval" type="double" value="0.02"/>
  </ParameterList>
</ParameterList>

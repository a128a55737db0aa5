<!-- The 3D hydrostatic tank without side walls: water 0.6 m deep (30 dx) over a bottom wall, periodic
     in x and y (0.21 m, 14 in-plane steps of the lattice), on the body-centred tetragonal lattice
     (c/a = 1.8) with Wendland C4 at h = 2 dx: the lattice question of README.md "In 3D" without the
     walls' edges. 2 s of damped settling, then 10 s = 5 000 steps of 2 ms. Measured (2026-12-21, one
     thread, 36 min): p within 0.64 %, max speed 0.070 mm/s (target 1e-3 sqrt(g H) = 2.4 mm/s),
     surface flat to 1e-7 dx; a mode grows from round-off at about 2 /s after t = 5 s (1e-5 m/s at
     t = 10 s). -->
<ParameterList name="Scene">
  <Parameter name="Include" type="string" value="tank3d.xml"/>
  <Parameter name="Name" type="string" value="hydrostatic_tank_3d_periodic"/>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0, -0.1}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.21, 0.21, 0.7}"/>
    <Parameter name="Periodic" type="string" value="x y"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <Parameter name="Lattice" type="string" value="Body Centred Tetragonal"/>
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Upper Corner" type="Array(double)" value="{0.21, 0.21, 0.6}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Upper Corner" type="Array(double)" value="{0.21, 0.21, 0.6}"/>
        <Parameter name="Layers" type="int" value="4"/>
        <Parameter name="Walled Faces" type="string" value="bottom"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Kernel">
    <Parameter name="Smoothing Length Factor" type="double" value="2.0"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <Parameter name="Settling Time" type="double" value="2.0"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/hydrostatic_tank_3d_periodic"/>
  </ParameterList>
</ParameterList>

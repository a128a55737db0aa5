<!-- Hydrostatic tank in 3D: water 0.3 m deep (z up) in a brim-full box 0.3 m x 0.3 m, walls on the four
     sides and the bottom, on the body-centred tetragonal lattice with c/a = 1.2, Wendland C4 at
     h = 1.5 dx, the second layer a surface row (Support Threshold 0.99). Target: p = rho g (H - z)
     within 1 % away from the first layer; max speed < 1e-3 sqrt(gH) = 1.7 mm/s over 5 000 steps after
     settling; a flat surface. MET (README.md, "In 3D"): 0.123 mm/s, p within 0.79 %,
     the surface flat to 0.0043 dx. On this lattice and h every motion of the deep fluid that the
     pressure equation cannot see is stable (lattice_modes.py: +1.4e-4); on c/a = 1.8 the deep layers
     slid, on c/a = 1 the top layer moved next to the walls. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="hydrostatic_tank_3d"/>
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="3"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.1, -0.1, -0.1}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.4, 0.4, 0.4}"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Density" type="double" value="1000.0"/>
    <Parameter name="Viscosity" type="double" value="1.0e-3"/>
    <Parameter name="Gravity" type="Array(double)" value="{0.0, 0.0, -9.81}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <Parameter name="Particle Spacing" type="double" value="0.02"/>
    <Parameter name="Lattice" type="string" value="Body Centred Tetragonal"/>
    <Parameter name="Axial Ratio" type="double" value="1.2"/>
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Kind" type="string" value="Fluid"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.3, 0.3, 0.3}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Kind" type="string" value="Wall"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0, 0.0}"/>
        <!-- Brim-full, as the 2D tank: no dry walls above the water. -->
        <Parameter name="Upper Corner" type="Array(double)" value="{0.3, 0.3, 0.3}"/>
        <Parameter name="Layers" type="int" value="3"/>
        <Parameter name="Walled Faces" type="string" value="left right front back bottom"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Kernel">
    <Parameter name="Type" type="string" value="Wendland C4"/>
    <!-- Wendland C4 at h = 1.5 dx: on c/a = 1.2 every motion of the deep fluid that the pressure
         equation cannot see is stable (lattice_modes.py: +1.4e-4; c/a 1: +3.1e-4, but its top layer
         moves next to the walls). -->
    <Parameter name="Smoothing Length Factor" type="double" value="1.5"/>
  </ParameterList>
  <ParameterList name="Free Surface">
    <!-- At h = 1.5 dx the second layer's Shepard sum is above the default 0.95: counted as a surface
         row it resists the layers' checkerboard (README, layer_response.py). -->
    <Parameter name="Support Threshold" type="double" value="0.99"/>
    <Parameter name="Transition Width" type="double" value="0.01"/>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Body Force, Viscosity, Free Surface, Pressure Projection, Walls"/>
    <ParameterList name="Body Force">
      <Parameter name="Ramp Time" type="double" value="0.2"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Pressure">
    <Parameter name="Wall Pressure" type="string" value="Extrapolated"/>
    <Parameter name="Surface Gradient Form" type="string" value="Symmetric"/>
    <Parameter name="Density Relaxation" type="double" value="0.01"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <!-- 4 s of damped settling, then 10 s from rest: 5 000 steps of 2 ms. -->
    <Parameter name="End Time" type="double" value="10.0"/>
    <Parameter name="Mode" type="string" value="Adaptive"/>
    <Parameter name="Maximum Time Step" type="double" value="2.0e-3"/>
    <Parameter name="Settling Time" type="double" value="4.0"/>
    <Parameter name="Settling Damping Time" type="double" value="0.3"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <!-- Extrapolated walls make the PPE non-symmetric: GMRES with the 3D multigrid preset (2.2x
         faster a step than BiCGStab + ILUT at this support, 270 neighbours a particle). -->
    <Parameter name="Include" type="string" value="cg-muelu-chebyshev.xml"/>
    <Parameter name="Solver Type" type="string" value="GMRES"/>
    <ParameterList name="Fallback">
      <Parameter name="Include" type="string" value="cg-muelu.xml"/>
      <Parameter name="Solver Type" type="string" value="GMRES"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/hydrostatic_tank_3d"/>
    <Parameter name="Snapshot Interval" type="double" value="1.0"/>
  </ParameterList>
</ParameterList>

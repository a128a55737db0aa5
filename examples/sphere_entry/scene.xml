<!-- The paper's 3D case (Nair & Tomar 2016, section 4, figures 16-19): a sphere of D = 1 in
     (0.0254 m), neutrally buoyant, enters still water at V0 = 1.6 m/s at first contact
     (Fr = V0 / sqrt(gD) = 3.2), free in every degree of freedom. The undisturbed surface is z = 0;
     the sphere starts D/4 above it (below). Tank 4 D x 4 D x 3 D deep: the impact (the deceleration
     peak comes at 0.2 r of immersion, under 2 ms) does not feel its walls. scripts/von_karman.py
     compares the deceleration with the paper's von Karman model (Eq. 24).
     D / dx = 20 (dx = 1.27 mm): 509 908 particles; a set of Geometry/Particle Spacing gives
     the convergence series (README). -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="sphere_entry"/>
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="3"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.065, -0.065, -0.09}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.065, 0.065, 0.1}"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Density" type="double" value="1000.0"/>
    <Parameter name="Viscosity" type="double" value="1.0e-3"/>
    <Parameter name="Gravity" type="Array(double)" value="{0.0, 0.0, -9.81}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <Parameter name="Particle Spacing" type="double" value="0.00127"/>
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Kind" type="string" value="Fluid"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{-0.0508, -0.0508, -0.0762}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.0508, 0.0508, 0.0}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Kind" type="string" value="Wall"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{-0.0508, -0.0508, -0.0762}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.0508, 0.0508, 0.0508}"/>
        <Parameter name="Layers" type="int" value="3"/>
        <Parameter name="Walled Faces" type="string" value="left right front back bottom"/>
      </ParameterList>
      <ParameterList name="Sphere">
        <Parameter name="Kind" type="string" value="Body"/>
        <Parameter name="Shape" type="string" value="Ellipsoid"/>
        <!-- The sphere starts D/4 above the water (its bottom at z = 6.35 mm, beyond the kernel's
             reach from the surface at D/dx >= 10) and meets it at 1.6 m/s after 3.9 ms of free
             fall (1.5606^2 + 2 g D/4 = 1.6^2): the force rises from zero as the water comes within
             the kernel's reach, instead of an impulse at the first step (README). -->
        <Parameter name="Centre" type="Array(double)" value="{0.0, 0.0, 0.01905}"/>
        <Parameter name="Semi-Axes" type="Array(double)" value="{0.0127, 0.0127, 0.0127}"/>
        <Parameter name="Density" type="double" value="1000.0"/>
        <Parameter name="Initial Velocity" type="Array(double)" value="{0.0, 0.0, -1.5606}"/>
        <!-- Shells at the spacing (core/Shape.hpp): the exact mass and a round bottom. The lattice
             sphere meets the water with a flat bottom layer, an impulse of 12-23 g at the first
             step (README). -->
        <Parameter name="Layout" type="string" value="Conforming"/>
        <!-- The paper's body particles: a high viscosity, so the surface drags the water (no slip). -->
        <Parameter name="Viscosity Factor" type="double" value="100.0"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Body Force, Viscosity, Free Surface, Pressure Projection, Walls, Shifting"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <!-- The approach (3.9 ms), the impact and the deceleration peak; the paper's figures 17-19 go on
         to the seal (0.1 s). -->
    <Parameter name="End Time" type="double" value="0.024"/>
    <Parameter name="Mode" type="string" value="Adaptive"/>
    <Parameter name="CFL Factor" type="double" value="0.2"/>
    <Parameter name="Maximum Time Step" type="double" value="1.0e-4"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <Parameter name="Include" type="string" value="cg-muelu-chebyshev.xml"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/sphere_entry"/>
    <Parameter name="Snapshot Interval" type="double" value="0.005"/>
    <!-- cavity.csv every 5 steps over the tank's inside (core/Cavity.hpp); the surface is z = 0. -->
    <ParameterList name="Cavity">
      <Parameter name="Every Steps" type="int" value="5"/>
      <Parameter name="Surface Level" type="double" value="0.0"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{-0.0508, -0.0508, -0.0762}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0.0508, 0.0508, 0.0508}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>

<!-- Taylor-Green vortex on the periodic unit square, Re = U L / nu = 100 (U = 1, L = 1, rho = 1).
     The maximum speed decays as exp(-8 pi^2 t / Re); compare.py measures the decay rate and the
     L1 velocity error against the exact field. Shifting keeps the particles from clustering. -->
<ParameterList name="Scene">
  <Parameter name="Name" type="string" value="taylor_green"/>
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="2"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{1.0, 1.0}"/>
    <Parameter name="Periodic" type="string" value="x y"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Density" type="double" value="1.0"/>
    <Parameter name="Viscosity" type="double" value="0.01"/>
    <Parameter name="Gravity" type="Array(double)" value="{0.0, 0.0}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <Parameter name="Particle Spacing" type="double" value="0.02"/>
    <ParameterList name="Blocks">
      <ParameterList name="Vortex">
        <Parameter name="Kind" type="string" value="Fluid"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{1.0, 1.0}"/>
        <Parameter name="Velocity Field" type="string" value="Taylor-Green"/>
        <Parameter name="Initial Velocity" type="Array(double)" value="{1.0, 0.0}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Viscosity, Pressure Projection, Shifting"/>
  </ParameterList>
  <ParameterList name="Pressure">
    <!-- Without a free surface the renormalised gradient pairs with the renormalised divergence;
         the symmetric gradient with it blows up within 40 steps here. -->
    <Parameter name="Gradient Form" type="string" value="Corrected"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <Parameter name="End Time" type="double" value="1.0"/>
    <Parameter name="Mode" type="string" value="Adaptive"/>
    <Parameter name="Maximum Time Step" type="double" value="5.0e-3"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <Parameter name="Include" type="string" value="cg-muelu.xml"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/taylor_green"/>
    <Parameter name="Snapshot Interval" type="double" value="0.1"/>
  </ParameterList>
</ParameterList>

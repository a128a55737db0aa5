<!-- A body moving and spinning through water in a periodic box without gravity or walls: the
     fluid's and the body's linear momentum must add up to a constant (RigidBody.MomentumIsConserved). -->
<ParameterList name="Scene">
  <ParameterList name="Domain">
    <Parameter name="Dimension" type="int" value="2"/>
    <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{1.0, 1.0}"/>
    <Parameter name="Periodic" type="string" value="x y"/>
  </ParameterList>
  <ParameterList name="Fluid">
    <Parameter name="Viscosity" type="double" value="0.05"/>
    <Parameter name="Gravity" type="Array(double)" value="{0.0, 0.0}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <Parameter name="Particle Spacing" type="double" value="0.04"/>
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Kind" type="string" value="Fluid"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{0.0, 0.0}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{1.0, 1.0}"/>
      </ParameterList>
      <ParameterList name="Body">
        <Parameter name="Kind" type="string" value="Body"/>
        <Parameter name="Shape" type="string" value="Ellipsoid"/>
        <Parameter name="Centre" type="Array(double)" value="{0.5, 0.5}"/>
        <Parameter name="Semi-Axes" type="Array(double)" value="{0.2, 0.13}"/>
        <Parameter name="Orientation" type="Array(double)" value="{20.0}"/>
        <Parameter name="Density" type="double" value="600.0"/>
        <Parameter name="Initial Velocity" type="Array(double)" value="{0.5, 0.2}"/>
        <Parameter name="Initial Angular Velocity" type="Array(double)" value="{3.0}"/>
        <Parameter name="Layout" type="string" value="Conforming"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Physics">
    <Parameter name="Modules" type="string" value="Viscosity, Pressure Projection"/>
  </ParameterList>
  <ParameterList name="Time Stepping">
    <Parameter name="End Time" type="double" value="0.05"/>
    <Parameter name="Mode" type="string" value="Fixed"/>
    <Parameter name="Time Step" type="double" value="1.0e-3"/>
  </ParameterList>
  <ParameterList name="Linear Solver">
    <Parameter name="Include" type="string" value="cg-chebyshev.xml"/>
  </ParameterList>
</ParameterList>

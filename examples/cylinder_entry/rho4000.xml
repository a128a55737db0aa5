<!-- The circle with density 4000 kg/m^3 at the same entry speed (paper section 4.3, figure 15; density 1000 is circle.xml). -->
<ParameterList name="Scene">
  <Parameter name="Include" type="string" value="base.xml"/>
  <Parameter name="Name" type="string" value="rho4000"/>
  <!-- A denser body goes deeper: the water 16 D deep (base.xml: 8 D). -->
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.2, -0.44}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Lower Corner" type="Array(double)" value="{-0.1016, -0.4064}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Lower Corner" type="Array(double)" value="{-0.1016, -0.4064}"/>
      </ParameterList>
      <ParameterList name="Cylinder">
        <Parameter name="Density" type="double" value="4000.0"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <ParameterList name="Cavity">
      <Parameter name="Lower Corner" type="Array(double)" value="{-0.1016, -0.4064}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>

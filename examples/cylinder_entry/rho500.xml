<!-- The circle with density 500 kg/m^3 at the same entry speed (paper section 4.3, figure 15; density 1000 is circle.xml). -->
<ParameterList name="Scene">
  <Parameter name="Include" type="string" value="base.xml"/>
  <Parameter name="Name" type="string" value="rho500"/>
  <ParameterList name="Geometry">
    <ParameterList name="Blocks">
      <ParameterList name="Cylinder">
        <Parameter name="Density" type="double" value="500.0"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>

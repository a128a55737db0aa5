<!-- Greenhow & Lin (1983), the neutrally buoyant cylinder: scene.xml with density 1000 kg/m^3. -->
<ParameterList name="Scene">
  <Parameter name="Include" type="string" value="scene.xml"/>
  <Parameter name="Name" type="string" value="greenhow_lin_neutral"/>
  <ParameterList name="Geometry">
    <ParameterList name="Blocks">
      <ParameterList name="Cylinder">
        <Parameter name="Density" type="double" value="1000.0"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Directory" type="string" value="output/greenhow_lin_neutral"/>
  </ParameterList>
</ParameterList>

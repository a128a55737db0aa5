<ParameterList name="Scene">
  <ParameterList name="Fluid">
    <Parameter name="Densty" type="double" value="1000.0"/>
  </ParameterList>
</ParameterList>

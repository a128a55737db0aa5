<!-- The circle in a tank 12 D wide and 10 D deep (base.xml: 8 D x 8 D): the tank is large enough
     when the two give the same entry (convergence.study.xml runs it at D / dx = 20; README). -->
<ParameterList name="Scene">
  <Parameter name="Include" type="string" value="base.xml"/>
  <Parameter name="Name" type="string" value="tank_wide"/>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.25, -0.28}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.25, 0.65}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Lower Corner" type="Array(double)" value="{-0.1524, -0.254}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.1524, 0.0}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Lower Corner" type="Array(double)" value="{-0.1524, -0.254}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.1524, 0.6096}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <ParameterList name="Cavity">
      <Parameter name="Lower Corner" type="Array(double)" value="{-0.1524, -0.254}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0.1524, 0.3048}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>

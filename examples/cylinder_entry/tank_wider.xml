<!-- The circle in a tank 16 D wide and 12 D deep (base.xml: 8 D x 8 D; tank_wide.xml: 12 D x 10 D):
     the third tank of the tank-size check, which says how much of the base tank's effect the wide
     tank still has (convergence.study.xml runs it at D / dx = 20; README). -->
<ParameterList name="Scene">
  <Parameter name="Include" type="string" value="base.xml"/>
  <Parameter name="Name" type="string" value="tank_wider"/>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.3, -0.33}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.3, 0.65}"/>
  </ParameterList>
  <ParameterList name="Geometry">
    <ParameterList name="Blocks">
      <ParameterList name="Water">
        <Parameter name="Lower Corner" type="Array(double)" value="{-0.2032, -0.3048}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.2032, 0.0}"/>
      </ParameterList>
      <ParameterList name="Tank">
        <Parameter name="Lower Corner" type="Array(double)" value="{-0.2032, -0.3048}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.2032, 0.6096}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Output">
    <ParameterList name="Cavity">
      <Parameter name="Lower Corner" type="Array(double)" value="{-0.2032, -0.3048}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0.2032, 0.3048}"/>
    </ParameterList>
  </ParameterList>
</ParameterList>

<!-- Elliptic cylinder of aspect ratio (width / height) 1.2 with the circle's area and density (semi-axes R sqrt(AR), R / sqrt(AR); R = 12.7 mm), touching the surface, at the same entry speed (paper section 4.1, figures 3-9). -->
<ParameterList name="Scene">
  <Parameter name="Include" type="string" value="base.xml"/>
  <Parameter name="Name" type="string" value="ar12"/>
  <ParameterList name="Geometry">
    <ParameterList name="Blocks">
      <ParameterList name="Cylinder">
        <Parameter name="Semi-Axes" type="Array(double)" value="{0.0139122, 0.0115935}"/>
        <Parameter name="Centre" type="Array(double)" value="{0.0, 0.0115935}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>

<!-- Elliptic cylinder of aspect ratio (width / height) 1.5 with the circle's area and density (semi-axes R sqrt(AR), R / sqrt(AR); R = 12.7 mm), touching the surface, at the same entry speed (paper section 4.1, figures 3-9). -->
<ParameterList name="Scene">
  <Parameter name="Include" type="string" value="base.xml"/>
  <Parameter name="Name" type="string" value="ar15"/>
  <ParameterList name="Geometry">
    <ParameterList name="Blocks">
      <ParameterList name="Cylinder">
        <Parameter name="Semi-Axes" type="Array(double)" value="{0.0155543, 0.0103695}"/>
        <Parameter name="Centre" type="Array(double)" value="{0.0, 0.0103695}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>

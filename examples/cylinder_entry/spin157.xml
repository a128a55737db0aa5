<!-- The circle spinning at 157 rad/s (counter-clockwise), its entry speed lowered so that its kinetic energy, translation + rotation from its own particles, equals the non-spinning circle's at 2.30 m/s (paper section 4.2, figures 10-14). -->
<ParameterList name="Scene">
  <Parameter name="Include" type="string" value="base.xml"/>
  <Parameter name="Name" type="string" value="spin157"/>
  <ParameterList name="Geometry">
    <ParameterList name="Blocks">
      <ParameterList name="Cylinder">
        <Parameter name="Initial Angular Velocity" type="Array(double)" value="{157.0}"/>
        <Parameter name="Equivalent Entry Speed" type="double" value="2.30"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>

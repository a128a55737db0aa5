<!-- A circular body thrown down and spinning in the air onto a floor, far from a small drop: the
     contact rule (Rigid Bodies/Contact Distance, Restitution 0) stops its approach to the floor
     (DistributedBody.ContactStopsItAsOnOneProcess). -->
<ParameterList name="Scene">
  <Parameter name="Include" type="string" value="body_free_fall.xml"/>
  <ParameterList name="Geometry">
    <ParameterList name="Blocks">
      <ParameterList name="Ball">
        <Parameter name="Centre" type="Array(double)" value="{0.0, -0.55}"/>
        <Parameter name="Initial Velocity" type="Array(double)" value="{0.5, -3.0}"/>
      </ParameterList>
      <ParameterList name="Floor">
        <Parameter name="Kind" type="string" value="Wall"/>
        <Parameter name="Lower Corner" type="Array(double)" value="{-0.9, -0.86}"/>
        <Parameter name="Upper Corner" type="Array(double)" value="{0.9, 0.9}"/>
        <Parameter name="Layers" type="int" value="3"/>
        <Parameter name="Walled Faces" type="string" value="bottom"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
</ParameterList>

<!-- The circular cylinder of the paper's section 4.1 (figures 1 and 2): density 1000, Fr = 4.6. -->
<ParameterList name="Scene">
  <Parameter name="Include" type="string" value="base.xml"/>
  <Parameter name="Name" type="string" value="circle"/>
</ParameterList>

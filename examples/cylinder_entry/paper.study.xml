<!-- The paper's water-entry study (Nair & Tomar 2016, section 4): every case at the default
     resolution D / dx = 40.   /usr/bin/python3 scripts/study.py examples/cylinder_entry/paper.study.xml
     (the ten cases' steps took 14.6 h of one core on this machine, so about 7.5 h at 2 cases at a
     time; README). A quicker pass at D / dx = 20:
     add  set "Geometry/Particle Spacing=0.00127"  and  output output/cylinder_entry/study_D20. -->
<ParameterList name="Study">
  <Parameter name="Output" type="string" value="output/cylinder_entry/study"/>
  <ParameterList name="Cases">
    <ParameterList name="circle"><Parameter name="Scene" type="string" value="circle.xml"/></ParameterList>
    <ParameterList name="ar0.5"><Parameter name="Scene" type="string" value="ar05.xml"/></ParameterList>
    <ParameterList name="ar0.8"><Parameter name="Scene" type="string" value="ar08.xml"/></ParameterList>
    <ParameterList name="ar1.2"><Parameter name="Scene" type="string" value="ar12.xml"/></ParameterList>
    <ParameterList name="ar1.5"><Parameter name="Scene" type="string" value="ar15.xml"/></ParameterList>
    <ParameterList name="spin157"><Parameter name="Scene" type="string" value="spin157.xml"/></ParameterList>
    <ParameterList name="spin200"><Parameter name="Scene" type="string" value="spin200.xml"/></ParameterList>
    <ParameterList name="rho500"><Parameter name="Scene" type="string" value="rho500.xml"/></ParameterList>
    <ParameterList name="rho2000"><Parameter name="Scene" type="string" value="rho2000.xml"/></ParameterList>
    <ParameterList name="rho4000"><Parameter name="Scene" type="string" value="rho4000.xml"/></ParameterList>
  </ParameterList>
  <!-- The paper's figures by family: shapes (figures 3-5), spin (10-12), density (15). -->
  <ParameterList name="Groups">
    <ParameterList name="shapes"><Parameter name="Cases" type="string" value="ar0.5 ar0.8 circle ar1.2 ar1.5"/></ParameterList>
    <ParameterList name="spin"><Parameter name="Cases" type="string" value="circle spin157 spin200"/></ParameterList>
    <ParameterList name="density"><Parameter name="Cases" type="string" value="rho500 circle rho2000 rho4000"/></ParameterList>
  </ParameterList>
</ParameterList>

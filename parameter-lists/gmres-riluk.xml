<!-- Restarted GMRES + Ifpack2 RILUK(1). -->
<ParameterList name="Linear Solver">
  <Parameter name="Solver Type" type="string" value="GMRES"/>
  <ParameterList name="Solver Parameters">
    <Parameter name="Convergence Tolerance" type="double" value="1e-8"/>
    <Parameter name="Maximum Iterations" type="int" value="1000"/>
    <Parameter name="Num Blocks" type="int" value="100"/>
  </ParameterList>
  <Parameter name="Preconditioner Package" type="string" value="Ifpack2"/>
  <Parameter name="Preconditioner Type" type="string" value="RILUK"/>
  <ParameterList name="Preconditioner Parameters">
    <Parameter name="fact: iluk level-of-fill" type="int" value="1"/>
  </ParameterList>
</ParameterList>

<!-- BiCGStab + Ifpack2 ILUT: robust default for the (possibly non-symmetric) PPE. -->
<ParameterList name="Linear Solver">
  <Parameter name="Solver Type" type="string" value="BiCGStab"/>
  <ParameterList name="Solver Parameters">
    <Parameter name="Convergence Tolerance" type="double" value="1e-8"/>
    <Parameter name="Maximum Iterations" type="int" value="1000"/>
  </ParameterList>
  <Parameter name="Preconditioner Package" type="string" value="Ifpack2"/>
  <Parameter name="Preconditioner Type" type="string" value="ILUT"/>
  <ParameterList name="Preconditioner Parameters">
    <Parameter name="fact: ilut level-of-fill" type="double" value="1.5"/>
    <Parameter name="fact: drop tolerance" type="double" value="1e-6"/>
  </ParameterList>
</ParameterList>

<!-- CG + Ifpack2 Chebyshev: for the symmetric positive definite PPE (equal particle volumes). -->
<ParameterList name="Linear Solver">
  <Parameter name="Solver Type" type="string" value="CG"/>
  <ParameterList name="Solver Parameters">
    <Parameter name="Convergence Tolerance" type="double" value="1e-8"/>
    <Parameter name="Maximum Iterations" type="int" value="2000"/>
  </ParameterList>
  <Parameter name="Preconditioner Package" type="string" value="Ifpack2"/>
  <Parameter name="Preconditioner Type" type="string" value="CHEBYSHEV"/>
  <ParameterList name="Preconditioner Parameters">
    <Parameter name="chebyshev: degree" type="int" value="3"/>
    <Parameter name="chebyshev: ratio eigenvalue" type="double" value="20.0"/>
  </ParameterList>
</ParameterList>

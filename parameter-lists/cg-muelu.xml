<!-- CG + MueLu smoothed-aggregation AMG: iteration count nearly independent of resolution. -->
<ParameterList name="Linear Solver">
  <Parameter name="Solver Type" type="string" value="CG"/>
  <ParameterList name="Solver Parameters">
    <Parameter name="Convergence Tolerance" type="double" value="1e-8"/>
    <Parameter name="Maximum Iterations" type="int" value="500"/>
  </ParameterList>
  <Parameter name="Preconditioner Package" type="string" value="MueLu"/>
  <ParameterList name="Preconditioner Parameters">
    <Parameter name="verbosity" type="string" value="none"/>
    <Parameter name="multigrid algorithm" type="string" value="sa"/>
    <Parameter name="max levels" type="int" value="10"/>
    <Parameter name="coarse: max size" type="int" value="500"/>
    <Parameter name="smoother: type" type="string" value="CHEBYSHEV"/>
    <ParameterList name="smoother: params">
      <Parameter name="chebyshev: degree" type="int" value="2"/>
    </ParameterList>
    <Parameter name="aggregation: type" type="string" value="uncoupled"/>
  </ParameterList>
</ParameterList>

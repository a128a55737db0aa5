<!-- CG + MueLu smoothed-aggregation AMG with a degree-2 Chebyshev smoother: the 3D preset. On the
     3D tank (246 000 particles, 113 neighbours a row) Ifpack2's Gauss-Seidel sweeps are a third of a
     whole step, and Chebyshev's matrix-vector products cost a third of them at the same iteration
     count (benchmarks/README.md). Chebyshev's V-cycle is positive definite only while the smoother
     knows lambda_max(D^-1 A): its polynomial changes sign just above boost x estimate, so an
     underestimate makes CG break down ("non-positive p^T A p"; with Ifpack2's 10 power iterations
     and boost 1.1 the drop at twice the example's strain rate fails at step 336). Here 30 power
     iterations and boost 1.3, and a step that CG still cannot solve is solved again with the
     symmetric Gauss-Seidel preset (cg-muelu.xml) and reported. -->
<ParameterList name="Linear Solver">
  <Parameter name="Solver Type" type="string" value="CG"/>
  <ParameterList name="Solver Parameters">
    <Parameter name="Convergence Tolerance" type="double" value="1e-7"/>
    <Parameter name="Maximum Iterations" type="int" value="500"/>
  </ParameterList>
  <Parameter name="Preconditioner Package" type="string" value="MueLu"/>
  <Parameter name="Preconditioner Reuse" type="int" value="5"/>
  <ParameterList name="Preconditioner Parameters">
    <Parameter name="verbosity" type="string" value="none"/>
    <Parameter name="multigrid algorithm" type="string" value="sa"/>
    <Parameter name="max levels" type="int" value="10"/>
    <Parameter name="coarse: max size" type="int" value="500"/>
    <Parameter name="smoother: type" type="string" value="CHEBYSHEV"/>
    <ParameterList name="smoother: params">
      <Parameter name="chebyshev: degree" type="int" value="2"/>
      <Parameter name="chebyshev: eigenvalue max iterations" type="int" value="30"/>
      <Parameter name="chebyshev: boost factor" type="double" value="1.3"/>
    </ParameterList>
    <Parameter name="aggregation: type" type="string" value="uncoupled"/>
    <!-- Distributed runs (mpirun): the coarse levels are moved onto fewer ranks (Zoltan2 on the
         particle positions plunge hands over), the coarsest onto one, where the direct solver
         (KLU2, a serial solver) sees the whole coarse matrix: left distributed, it factors each
         rank's block alone and the V-cycle is wrong (disc of test_distributed_poisson on 2 ranks:
         114 CG iterations instead of 19; repartitioned: 20). No effect on one rank. -->
    <Parameter name="repartition: enable" type="bool" value="true"/>
    <Parameter name="repartition: partitioner" type="string" value="zoltan2"/>
    <Parameter name="repartition: start level" type="int" value="1"/>
    <Parameter name="repartition: min rows per proc" type="int" value="1000"/>
    <Parameter name="repartition: max imbalance" type="double" value="1.2"/>
  </ParameterList>
  <Parameter name="On Failure" type="string" value="Fallback"/>
  <ParameterList name="Fallback">
    <Parameter name="Include" type="string" value="cg-muelu.xml"/>
  </ParameterList>
</ParameterList>

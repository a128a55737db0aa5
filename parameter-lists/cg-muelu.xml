<!-- CG + MueLu smoothed-aggregation AMG: iteration count nearly independent of resolution.
     Symmetric Gauss-Seidel smoothing keeps the V-cycle symmetric positive definite on the SPD PPE
     matrix, so CG cannot break down on it: the Chebyshev smoother's power-iteration estimate of
     lambda_max (10 steps) fell short on a drop at twice the example's strain rate, the polynomial
     went negative at the top of the spectrum and CG stopped with "non-positive p^T A p" (step 336),
     where unpreconditioned CG finished. Preconditioner Reuse 5: the hierarchy is set up at every
     fifth step and applied to the four between (dam break at L/40, tolerance 1e-8: 16.3 s -> 12.6 s, 12.5 PPE
     iterations instead of 10.6; benchmarks/README.md). Tolerance 1e-7 (was 1e-8): 13 % fewer
     iterations; of the validation results only Taylor-Green's decay-rate error moves, 0.63 -> 0.56 %
     (1e-6 would save 26 % and move it to 0.41 %: the solver's error no longer small beside the
     method's). -->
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
    <Parameter name="smoother: type" type="string" value="RELAXATION"/>
    <ParameterList name="smoother: params">
      <Parameter name="relaxation: type" type="string" value="Symmetric Gauss-Seidel"/>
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
</ParameterList>

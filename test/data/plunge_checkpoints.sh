#!/bin/sh
# A plunge run that stops as plunge does (unit:study-interrupt): it prints progress lines; on SIGINT
# it writes OUTPUT/checkpoint.rankR (R its MPI rank, 0 without mpirun) and exits 130, on SIGTERM it
# exits 143 without writing anything, as a plunge that mpirun takes down before its checkpoint.
out=""
prev=""
for a in "$@"; do
  [ "$prev" = "--output" ] && out="$a"
  prev="$a"
done
mkdir -p "$out"
rank=${OMPI_COMM_WORLD_RANK:-0}
trap 'echo interrupted > "$out/checkpoint.rank$rank"; exit 130' INT
trap 'exit 143' TERM
while :; do
  echo "t = 0.001 s  0.4 %  step 10  1.0 steps/s  elapsed 00:10  ETA 40:00"
  sleep 0.2
done

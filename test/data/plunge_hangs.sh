#!/bin/sh
# A plunge run that hangs like a deadlocked MPI rank (unit:study-stalled-case): one progress line,
# then silence, deaf to SIGTERM and SIGINT.
echo "t = 0.001 s  0.4 %  step 10  1.0 steps/s  elapsed 00:10  ETA 40:00"
trap '' TERM INT
exec sleep 600

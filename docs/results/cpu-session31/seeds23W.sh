#!/bin/bash
# Session 31: held-out seeds 2-3 of trial W (fov 110) with the camera controller's turn_max_mps=4.1667 and RIGHT's
# lateral kp 1.0 (added to a copy of the 2-seed folder; the benchmark resumes it), then the shipped student (session 27's
# daggerE, fov 90) with the same controller on seeds 0-1, to part the camera's share from the controller's
set -e
M=/work/main; T=$M/runs/s31/times.txt; P=$M/.venv/bin/python
cd /tmp/wtW
C="--controller turn_max_mps=4.1667 --controller lateral.2.kp=1.0"
B="--agent camera --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --workers 2 --quiet"
/usr/bin/time -f "eval_daggerW_cap_r10 seeds 2-3 %e s" -a -o $T $P -m lbc.cli benchmark $B --seeds 4 $C \
  --checkpoint $M/runs/s31/daggerW/model.pt --out $M/runs/s31/eval_daggerW_cap_r10_4seeds
/usr/bin/time -f "eval_daggerE_cap_r10 %e s" -a -o $T $P -m lbc.cli benchmark $B --seeds 2 $C \
  --checkpoint $M/docs/results/cpu-session27/daggerE/model.pt --out $M/runs/s31/eval_daggerE_cap_r10
echo doneS23 >> $T

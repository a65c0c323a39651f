#!/bin/bash
# Session 31: held-out seeds 2-3 of the shipped student (session 27's daggerE) with turn_max_mps=4.1667 and RIGHT's
# lateral kp 1.0 (added to a copy of its 2-seed folder)
set -e
M=/work/main; T=$M/runs/s31/times.txt; P=$M/.venv/bin/python
until grep -q doneS23 $T; do sleep 10; done
cd /tmp/wtW
cp -r $M/runs/s31/eval_daggerE_cap_r10 $M/runs/s31/eval_daggerE_cap_r10_4seeds
C="--controller turn_max_mps=4.1667 --controller lateral.2.kp=1.0"
B="--agent camera --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --workers 2 --quiet"
/usr/bin/time -f "eval_daggerE_cap_r10 seeds 2-3 %e s" -a -o $T $P -m lbc.cli benchmark $B --seeds 4 $C \
  --checkpoint $M/docs/results/cpu-session27/daggerE/model.pt --out $M/runs/s31/eval_daggerE_cap_r10_4seeds
echo doneE23 >> $T

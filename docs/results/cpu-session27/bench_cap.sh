#!/bin/bash
# Session 27: the shipped student, the acceptance benchmark, its target speed limited to the expert's turn speed
# (15 km/h) under LEFT / RIGHT: with RIGHT's lateral kp as shipped (1.4), then with 1.0
PY=/work/main/.venv/bin/python
OUT=/work/main/runs/s27
cd /work/main
B="--agent camera --checkpoint docs/results/cpu-session14/dagger4/model.pt --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --quiet"
t0=$(date +%s)
$PY -m lbc.cli benchmark $B --controller turn_max_mps=4.1667 --out $OUT/eval_cap
echo "eval_cap $(( $(date +%s)-t0 )) s" >> $OUT/times.txt
t0=$(date +%s)
$PY -m lbc.cli benchmark $B --controller turn_max_mps=4.1667 --controller lateral.2.kp=1.0 --out $OUT/eval_cap_r10
echo "eval_cap_r10 $(( $(date +%s)-t0 )) s" >> $OUT/times.txt

#!/bin/bash
# Session 27: the shipped student, the acceptance benchmark, RIGHT's lateral kp 1.0 (the teacher's) instead of 1.4
PY=/work/main/.venv/bin/python
OUT=/work/main/runs/s27
cd /work/main
t0=$(date +%s)
$PY -m lbc.cli benchmark --agent camera --checkpoint docs/results/cpu-session14/dagger4/model.pt --controller lateral.2.kp=1.0 \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --quiet --out $OUT/eval_r10
echo "eval_r10 $(( $(date +%s)-t0 )) s" >> $OUT/times.txt

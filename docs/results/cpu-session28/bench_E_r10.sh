#!/bin/bash
# Session 28: the shipped student (session 27's E), the acceptance benchmark, RIGHT's lateral kp 1.0 instead of 1.4
PY=/work/main/.venv/bin/python
OUT=/work/main/runs/s28
cd /work/main
t0=$(date +%s)
$PY -m lbc.cli benchmark --agent camera --checkpoint docs/results/cpu-session27/daggerE/model.pt --controller lateral.2.kp=1.0 \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --quiet --out $OUT/eval_E_r10
echo "eval_E_r10 $(( $(date +%s)-t0 )) s" >> $OUT/times.txt

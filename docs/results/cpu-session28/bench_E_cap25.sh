#!/bin/bash
# Session 28: the shipped student (session 27's E), the acceptance benchmark, turn speed at most 2.5 m/s under LEFT / RIGHT
PY=/work/main/.venv/bin/python
OUT=/work/main/runs/s28
cd /work/main
while pgrep -f chainG.sh > /dev/null; do sleep 10; done
t0=$(date +%s)
$PY -m lbc.cli benchmark --agent camera --checkpoint docs/results/cpu-session27/daggerE/model.pt --controller turn_max_mps=2.5 \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --quiet --out $OUT/eval_E_cap25
echo "eval_E_cap25 $(( $(date +%s)-t0 )) s" >> $OUT/times.txt

#!/bin/bash
# Session 35: the shipped student E with a brake head fitted on its frozen features (fit_brake_head.py; E's waypoints
# unchanged), the acceptance command
set -e
M=/work/main; R=$M/runs/s35; T=$R/times.txt; P=$M/.venv/bin/python
cd $M/docs/results/cpu-session35
cd $M
/usr/bin/time -f "eval_E_head %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $R/E_head/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 \
  --out $R/eval_E_head > $R/eval_E_head.log 2>&1
echo doneEhead >> $T

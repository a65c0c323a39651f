#!/bin/bash
# Session 38: the shipped student (W) by the README's acceptance command with the camera controller's new default
# (RIGHT's lateral kp 1.0), alone on the machine: the same controller as eval_daggerW_r10's override.
set -e
cd /work/main
R=runs/s38; T=$R/times.txt; P=.venv/bin/python
export PYTHONPATH=.
s=$(date +%s)
$P -m lbc.cli benchmark --agent camera --checkpoint docs/results/cpu-session38/daggerW/model.pt --suite nocrash \
  --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --quiet --out $R/eval_W_final
echo "eval_W_final $(( $(date +%s) - s )) s" >> $T

#!/bin/bash
# Session 38: W's student with RIGHT's lateral gain at the teacher's 1.0 (session 27's trade on the shipped student:
# the kerb corner's pedestrians for the exit road's standing cars), the acceptance command, alone on the machine.
set -e
cd /work/main
R=runs/s38; T=$R/times.txt; P=.venv/bin/python
export PYTHONPATH=.
s=$(date +%s)
$P -m lbc.cli benchmark --agent camera --checkpoint $R/daggerW/model.pt --suite nocrash --tasks regular --town town01 \
  --weathers train --weather-mode cycle --workers 2 --quiet --seeds ${SEEDS:-2} --controller lateral.2.kp=1.0 \
  --out $R/eval_daggerW_r10
echo "eval_daggerW_r10_seeds${SEEDS:-2} $(( $(date +%s) - s )) s" >> $T

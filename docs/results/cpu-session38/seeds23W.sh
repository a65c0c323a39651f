#!/bin/bash
# Session 38: W's student on the held-out seeds 2-3 (the acceptance folder extended to --seeds 4), alone on the machine.
set -e
cd /work/main
R=runs/s38; T=$R/times.txt; P=.venv/bin/python
export PYTHONPATH=.
s=$(date +%s)
$P -m lbc.cli benchmark --agent camera --checkpoint $R/daggerW/model.pt --suite nocrash --tasks regular --town town01 \
  --weathers train --weather-mode cycle --workers 2 --quiet --seeds 4 --out $R/eval_daggerW
echo "eval_daggerW_seeds23 $(( $(date +%s) - s )) s" >> $T

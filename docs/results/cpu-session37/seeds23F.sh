#!/bin/bash
# Session 37, after chainF.sh: F's held-out seeds 2-3 (its acceptance folder extended to 4 seeds)
cd /work/main
s=$(date +%s)
.venv/bin/python -m lbc.cli benchmark --agent camera --checkpoint runs/s37/daggerF/model.pt --suite nocrash --tasks regular \
  --town town01 --weathers train --weather-mode cycle --seeds 4 --workers 2 --quiet --out runs/s37/eval_daggerF
echo "eval_daggerF_seeds23 $(( $(date +%s) - s )) s" >> runs/s37/times.txt

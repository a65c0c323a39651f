#!/bin/bash
# Session 23 (second try), from /work/main at ef90b03, after chain.sh: the teacher's recipe with training seed 1 on
# the chain's data (the new signals), then the acceptance benchmark (25 town01 routes x 3 seeds): a second draw.
set -e
T=runs/s23/times.txt
/usr/bin/time -f "privileged_seed1 %e s" -a -o $T \
  .venv/bin/python -m lbc.cli train privileged --profile cpu --data runs/s23/data --out runs/s23/pv_seed1 --seed 1
/usr/bin/time -f "eval_pv_seed1 %e s" -a -o $T \
  .venv/bin/python -m lbc.cli benchmark --agent privileged --checkpoint runs/s23/pv_seed1/model.pt --suite nocrash \
  --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 3 --workers 2 --out runs/s23/eval_pv_seed1

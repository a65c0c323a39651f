#!/bin/bash
# as run from the session-20 worktree after bench_dense.sh: the shipped teacher on the acceptance routes x 3 seeds,
# on this session's machine (its figure, 70 / 75, was measured on session 14's)
set -e
while pgrep -f bench_dense.sh > /dev/null; do sleep 20; done
/usr/bin/time -f "eval_pv_shipped %e s" -a -o runs/s20/times.txt \
.venv/bin/python -m lbc.cli benchmark --agent privileged --checkpoint docs/results/cpu-session14/privileged/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 3 --workers 2 \
  --out runs/s20/eval_pv_shipped

#!/bin/bash
# as run from a worktree of /work/main at the session-20 creep commit (runs/ and .venv linked to /work/main's)
set -e
for after in 45 20; do
  /usr/bin/time -f "eval_camera_creep${after} %e s" -a -o runs/s20/times.txt \
  .venv/bin/python -m lbc.cli benchmark --agent camera --checkpoint docs/results/cpu-session14/dagger4/model.pt \
    --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 \
    --controller creep_after_s=${after} --out runs/s20/eval_camera_creep${after}
done

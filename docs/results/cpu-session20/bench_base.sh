#!/bin/bash
# as run from the session-20 worktree after bench_creep.sh: the shipped student with the profile's controller, the
# same code (a rerun of session 14's acceptance benchmark, for a comparison within one session)
set -e
while pgrep -f bench_creep.sh > /dev/null; do sleep 20; done
/usr/bin/time -f "eval_camera_base %e s" -a -o runs/s20/times.txt \
.venv/bin/python -m lbc.cli benchmark --agent camera --checkpoint docs/results/cpu-session14/dagger4/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 \
  --out runs/s20/eval_camera_base

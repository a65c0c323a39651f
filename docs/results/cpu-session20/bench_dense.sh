#!/bin/bash
# as run from the session-20 worktree after bench_seeds4.sh: the shipped student in NoCrash dense traffic (the same
# 25 town01 routes, 2 seeds), with and without the creep
set -e
while pgrep -f bench_seeds4.sh > /dev/null; do sleep 20; done
for v in creep45 base; do
  extra=""; [ $v = creep45 ] && extra="--controller creep_after_s=45"
  /usr/bin/time -f "eval_camera_${v}_dense %e s" -a -o runs/s20/times.txt \
  .venv/bin/python -m lbc.cli benchmark --agent camera --checkpoint docs/results/cpu-session14/dagger4/model.pt \
    --suite nocrash --tasks dense --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 \
    $extra --out runs/s20/eval_camera_${v}_dense
done

#!/bin/bash
# as run from the session-20 worktree after bench_base.sh: copies of the two 2-seed folders (creep45, base)
# resumed with --seeds 4, which adds seeds 2-3 (50 new episodes each) and keeps the first 50 records
set -e
for v in creep45 base; do
  extra=""; [ $v = creep45 ] && extra="--controller creep_after_s=45"
  /usr/bin/time -f "eval_camera_${v}_seeds4 (seeds 2-3) %e s" -a -o runs/s20/times.txt \
  .venv/bin/python -m lbc.cli benchmark --agent camera --checkpoint docs/results/cpu-session14/dagger4/model.pt \
    --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 4 --workers 2 \
    $extra --out runs/s20/eval_camera_${v}_seeds4
done

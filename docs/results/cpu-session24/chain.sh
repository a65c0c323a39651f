#!/bin/bash
# Session 24 (fourth try): final code (5b083f9+) on the acceptance command, the autopilot, then the
# shipped agents with the route tracker before 3705fe4 (worktree /tmp/wt23 at 2194838) on the same machine
set -e
PY=/work/main/.venv/bin/python
OUT=/work/main/runs/s24
B="--suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --workers 2"
run() { name=$1; shift; t0=$(date +%s); $PY -m lbc.cli benchmark "$@" $B --out $OUT/$name; echo "$name $(( $(date +%s)-t0 )) s" >> $OUT/times.txt; }
cd /work/main
run eval_camera_shipped --agent camera --checkpoint docs/results/cpu-session14/dagger4/model.pt --seeds 2
run eval_pv_shipped --agent privileged --checkpoint docs/results/cpu-session23/privileged/model.pt --seeds 3
run eval_autopilot --agent autopilot --seeds 3
cd /tmp/wt23
run eval_camera_shipped_old_tracker --agent camera --checkpoint docs/results/cpu-session14/dagger4/model.pt --seeds 2
run eval_pv_shipped_old_tracker --agent privileged --checkpoint docs/results/cpu-session23/privileged/model.pt --seeds 3
echo done >> $OUT/times.txt

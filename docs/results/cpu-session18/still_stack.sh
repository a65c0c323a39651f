#!/bin/bash
# session 18: the two-image student after 1 DAgger iteration, benchmarked with its stack filled by the newest image
# repeated (a still scene, as its side views were in training; still_stack_worktree_edit.diff, switched on by the
# environment variable), the acceptance command otherwise
step() { local name=$1; shift; local t0=$(date +%s); "$@"; local rc=$?; echo "$name rc=$rc $(( $(date +%s) - t0 )) s" >> /work/main/runs/s18/times.txt; return $rc; }
PY=/work/main/.venv/bin/python
cd /tmp/wt18
LBC_STILL_STACK=1 step eval_dagger1_frames2_still $PY -m lbc.cli benchmark --agent camera --checkpoint runs/s18/dagger1_frames2/model.pt --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out runs/s18/eval_dagger1_frames2_still

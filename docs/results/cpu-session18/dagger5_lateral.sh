#!/bin/bash
# session 18: a 5th DAgger iteration of the shipped student with the cross-track part of the L1 weighted 2x
# (dagger5_lateral_worktree_edit.diff: lateral_weight=2.0, iterations=5), from its 4-iteration state (last.pt of
# runs/s14/dagger4, the buffer of iterations 1-4 hard-linked from runs/s14/dagger5, as in session 16); then benchmark
step() { local name=$1; shift; local t0=$(date +%s); "$@"; local rc=$?; echo "$name rc=$rc $(( $(date +%s) - t0 )) s" >> /work/main/runs/s18/times.txt; return $rc; }
PY=/work/main/.venv/bin/python
cd /tmp/wt18b
step dagger5_lateral $PY -m lbc.cli train dagger --profile cpu --data runs/cpu/data --out runs/s18/dagger5_lateral --teacher docs/results/cpu-session12/privileged/model.pt --init runs/cpu/distill/model.pt || exit 1
step eval_dagger5_lateral $PY -m lbc.cli benchmark --agent camera --checkpoint runs/s18/dagger5_lateral/model.pt --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out runs/s18/eval_dagger5_lateral

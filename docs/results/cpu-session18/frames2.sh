#!/bin/bash
# session 18: a camera net that sees two images, the current one and the one 0.3 s before (frames=2, frame_gap=3;
# frames2_worktree_edit.diff), distilled by the documented command on the shipped student's data and teacher, then
# the cpu profile's DAgger, stopped after iteration 1 for a benchmark (the width-16 single-image student after 1
# iteration: 18 / 50, session 13)
step() { local name=$1; shift; local t0=$(date +%s); "$@"; local rc=$?; echo "$name rc=$rc $(( $(date +%s) - t0 )) s" >> /work/main/runs/s18/times.txt; return $rc; }
PY=/work/main/.venv/bin/python
cd /tmp/wt18
step distill_frames2 $PY -m lbc.cli train distill --profile cpu --data runs/cpu/data --teacher docs/results/cpu-session12/privileged/model.pt --out runs/s18/distill_frames2 || exit 1
DAG="$PY -m lbc.cli train dagger --profile cpu --data runs/cpu/data --out runs/s18/dagger_frames2 --teacher docs/results/cpu-session12/privileged/model.pt --init runs/s18/distill_frames2/model.pt"
t0=$(date +%s)
$DAG &
until $PY -c "import sys,torch; sys.exit(0 if torch.load('/work/main/runs/s18/dagger_frames2/last.pt',weights_only=False)['iteration']>=1 else 1)" 2>/dev/null; do sleep 30; done
pkill -f "out runs/s18/dagger_frames2"; wait
echo "dagger_frames2 iteration 1 (stopped after it) $(( $(date +%s) - t0 )) s" >> /work/main/runs/s18/times.txt
mkdir -p /work/main/runs/s18/dagger1_frames2 && cp /work/main/runs/s18/dagger_frames2/model.pt /work/main/runs/s18/dagger1_frames2/
step eval_dagger1_frames2 $PY -m lbc.cli benchmark --agent camera --checkpoint runs/s18/dagger1_frames2/model.pt --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out runs/s18/eval_dagger1_frames2

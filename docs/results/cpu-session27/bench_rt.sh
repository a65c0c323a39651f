#!/bin/bash
# Session 27: the shipped student, the acceptance benchmark, RIGHT steered as the teacher steers it (waypoint 2, kp 1.0)
PY=/work/main/.venv/bin/python
OUT=/work/main/runs/s27
cd /work/main
B="--agent camera --checkpoint docs/results/cpu-session14/dagger4/model.pt --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --quiet"
while pgrep -f bench_cap.sh > /dev/null; do sleep 10; done
t0=$(date +%s)
$PY -m lbc.cli benchmark $B --controller waypoint_index.2=2 --controller lateral.2.kp=1.0 --out $OUT/eval_rt
echo "eval_rt $(( $(date +%s)-t0 )) s" >> $OUT/times.txt

#!/bin/bash
# session 17: distillation of a width-32 camera net (the cpu profile's is width 16), same data and teacher as the shipped student
step() { local name=$1; shift; local t0=$(date +%s); "$@"; local rc=$?; echo "$name rc=$rc $(( $(date +%s) - t0 )) s" >> /work/main/runs/s17/times.txt; return $rc; }
PY=/work/main/.venv/bin/python
cd /tmp/wt17
step distill_w32 $PY -m lbc.cli train distill --profile cpu --data runs/cpu/data --teacher docs/results/cpu-session12/privileged/model.pt --out runs/s17/distill_w32

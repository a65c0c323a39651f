#!/bin/bash
# session 17: the width-32 student's DAgger (the cpu profile's 4 iterations, documented command) after its distillation;
# stopped after iteration 2 for a benchmark of that student alone, then resumed by the same command
step() { local name=$1; shift; local t0=$(date +%s); "$@"; local rc=$?; echo "$name rc=$rc $(( $(date +%s) - t0 )) s" >> /work/main/runs/s17/times.txt; return $rc; }
PY=/work/main/.venv/bin/python
cd /tmp/wt17
until grep -q "^distill_w32 rc=0" /work/main/runs/s17/times.txt 2>/dev/null; do sleep 20; done
DAG="$PY -m lbc.cli train dagger --profile cpu --data runs/cpu/data --out runs/s17/dagger_w32 --teacher docs/results/cpu-session12/privileged/model.pt --init runs/s17/distill_w32/model.pt"
t0=$(date +%s)
$DAG &
until $PY -c "import sys,torch; sys.exit(0 if torch.load('/work/main/runs/s17/dagger_w32/last.pt',weights_only=False)['iteration']>=2 else 1)" 2>/dev/null; do sleep 30; done
pkill -f "out runs/s17/dagger_w32"; wait
echo "dagger_w32 iterations 1-2 (stopped after the 2nd) $(( $(date +%s) - t0 )) s" >> /work/main/runs/s17/times.txt
mkdir -p /work/main/runs/s17/dagger2_w32 && cp /work/main/runs/s17/dagger_w32/model.pt /work/main/runs/s17/dagger2_w32/
step eval_dagger2_w32 $PY -m lbc.cli benchmark --agent camera --checkpoint runs/s17/dagger2_w32/model.pt --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out runs/s17/eval_dagger2_w32
step dagger_w32_resume $DAG
step eval_dagger4_w32 $PY -m lbc.cli benchmark --agent camera --checkpoint runs/s17/dagger_w32/model.pt --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out runs/s17/eval_dagger4_w32

#!/bin/bash
# session 17 (replaces up4.sh after its distillation had started, to benchmark after DAgger iteration 1 instead of 2:
# the width-16 student after 1 iteration is measured, 18 / 50, session 14): wait for the distillation, then the cpu
# profile's DAgger (documented command), stopped after iteration 1 for a benchmark alone, then resumed
step() { local name=$1; shift; local t0=$(date +%s); "$@"; local rc=$?; echo "$name rc=$rc $(( $(date +%s) - t0 )) s" >> /work/main/runs/s17/times.txt; return $rc; }
PY=/work/main/.venv/bin/python
cd /tmp/wt17
while pgrep -f "out runs/s17/distill_up4" > /dev/null; do sleep 15; done
echo "distill_up4 ended $(date +%s) (started by up4.sh)" >> /work/main/runs/s17/times.txt
test -f runs/s17/distill_up4/model.pt || exit 1
DAG="$PY -m lbc.cli train dagger --profile cpu --data runs/cpu/data --out runs/s17/dagger_up4 --teacher docs/results/cpu-session12/privileged/model.pt --init runs/s17/distill_up4/model.pt"
t0=$(date +%s)
$DAG &
until $PY -c "import sys,torch; sys.exit(0 if torch.load('/work/main/runs/s17/dagger_up4/last.pt',weights_only=False)['iteration']>=1 else 1)" 2>/dev/null; do sleep 30; done
pkill -f "out runs/s17/dagger_up4"; wait
echo "dagger_up4 iteration 1 (stopped after it) $(( $(date +%s) - t0 )) s" >> /work/main/runs/s17/times.txt
mkdir -p /work/main/runs/s17/dagger1_up4 && cp /work/main/runs/s17/dagger_up4/model.pt /work/main/runs/s17/dagger1_up4/
step eval_dagger1_up4 $PY -m lbc.cli benchmark --agent camera --checkpoint runs/s17/dagger1_up4/model.pt --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out runs/s17/eval_dagger1_up4
step dagger_up4_resume $DAG
step eval_dagger4_up4 $PY -m lbc.cli benchmark --agent camera --checkpoint runs/s17/dagger_up4/model.pt --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out runs/s17/eval_dagger4_up4

#!/bin/bash
# session 17: camera net with a 4th up-sampling stage (heatmaps 96x48 instead of 48x24; up_channels 64,64,32,16), distilled,
# then the cpu profile's DAgger (documented commands), stopped after iteration 2 for a benchmark alone, then resumed
step() { local name=$1; shift; local t0=$(date +%s); "$@"; local rc=$?; echo "$name rc=$rc $(( $(date +%s) - t0 )) s" >> /work/main/runs/s17/times.txt; return $rc; }
PY=/work/main/.venv/bin/python
cd /tmp/wt17
step distill_up4 $PY -m lbc.cli train distill --profile cpu --data runs/cpu/data --teacher docs/results/cpu-session12/privileged/model.pt --out runs/s17/distill_up4 || exit 1
DAG="$PY -m lbc.cli train dagger --profile cpu --data runs/cpu/data --out runs/s17/dagger_up4 --teacher docs/results/cpu-session12/privileged/model.pt --init runs/s17/distill_up4/model.pt"
t0=$(date +%s)
$DAG &
until $PY -c "import sys,torch; sys.exit(0 if torch.load('/work/main/runs/s17/dagger_up4/last.pt',weights_only=False)['iteration']>=2 else 1)" 2>/dev/null; do sleep 30; done
pkill -f "out runs/s17/dagger_up4"; wait
echo "dagger_up4 iterations 1-2 (stopped after the 2nd) $(( $(date +%s) - t0 )) s" >> /work/main/runs/s17/times.txt
mkdir -p /work/main/runs/s17/dagger2_up4 && cp /work/main/runs/s17/dagger_up4/model.pt /work/main/runs/s17/dagger2_up4/
step eval_dagger2_up4 $PY -m lbc.cli benchmark --agent camera --checkpoint runs/s17/dagger2_up4/model.pt --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out runs/s17/eval_dagger2_up4
step dagger_up4_resume $DAG
step eval_dagger4_up4 $PY -m lbc.cli benchmark --agent camera --checkpoint runs/s17/dagger_up4/model.pt --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out runs/s17/eval_dagger4_up4

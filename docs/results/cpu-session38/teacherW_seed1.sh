#!/bin/bash
# Session 38: a second training of W's teacher (training seed 1, the same data and profile), its acceptance benchmark
# (3 seeds): how much of W's 71 / 75 is the draw.
set -e
cd /work/main
R=runs/s38; D=runs/s37/data; T=$R/times.txt; P=.venv/bin/python
export PYTHONPATH=.
t() { local name=$1; shift; local s=$(date +%s); "$@"; echo "$name $(( $(date +%s) - s )) s" >> $T; }
t privilegedW_seed1 $P -m lbc.cli train privileged --profile cpu --data $D --seed 1 --quiet --out $R/privilegedW_seed1
t eval_privilegedW_seed1 $P -m lbc.cli benchmark --agent privileged --checkpoint $R/privilegedW_seed1/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 3 --workers 2 --quiet \
  --out $R/eval_privilegedW_seed1

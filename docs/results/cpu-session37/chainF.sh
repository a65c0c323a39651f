#!/bin/bash
# Session 37, after chain.sh: the camera stages (distill, DAgger) of the shipped teacher on chain.sh's data (collected in
# the world where pedestrians yield), then the acceptance benchmark: does the chain's student fall with its teacher?
set -e
cd /work/main
R=runs/s37; T=$R/times.txt; P=.venv/bin/python; PV=docs/results/cpu-session23/privileged/model.pt
t() { local name=$1; shift; local s=$(date +%s); "$@"; echo "$name $(( $(date +%s) - s )) s" >> $T; }
t distillF $P -m lbc.cli train distill --profile cpu --data $R/data --teacher $PV --out $R/distillF
t daggerF $P -m lbc.cli train dagger --profile cpu --data $R/data --teacher $PV --init $R/distillF/model.pt --out $R/daggerF
t eval_daggerF $P -m lbc.cli benchmark --agent camera --checkpoint $R/daggerF/model.pt --suite nocrash --tasks regular \
  --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --quiet --out $R/eval_daggerF
echo doneF >> $T

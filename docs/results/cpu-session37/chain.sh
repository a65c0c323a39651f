#!/bin/bash
# Session 37: the cpu chain from scratch by the README's commands in the world where pedestrians yield to the ego
# (session 36's default; the shipped teacher and student were trained on data of the earlier world), timed stage by
# stage, alone on the machine; then the acceptance benchmarks of its student (2 seeds) and teacher (3 seeds).
set -e
cd /work/main
R=runs/s37; T=$R/times.txt; P=.venv/bin/python
t() { local name=$1; shift; local s=$(date +%s); "$@"; echo "$name $(( $(date +%s) - s )) s" >> $T; }
t collect $P -m lbc.cli collect --profile cpu --out $R/data --workers 2
t privileged $P -m lbc.cli train privileged --profile cpu --data $R/data --out $R/privileged
t distill $P -m lbc.cli train distill --profile cpu --data $R/data --teacher $R/privileged/model.pt --out $R/distill
t dagger $P -m lbc.cli train dagger --profile cpu --data $R/data --teacher $R/privileged/model.pt \
  --init $R/distill/model.pt --out $R/dagger
B="--suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --workers 2 --quiet"
t eval_camera $P -m lbc.cli benchmark --agent camera --checkpoint $R/dagger/model.pt $B --seeds 2 --out $R/eval_camera
t eval_privileged $P -m lbc.cli benchmark --agent privileged --checkpoint $R/privileged/model.pt $B --seeds 3 \
  --out $R/eval_privileged
echo done >> $T

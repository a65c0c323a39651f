#!/bin/bash
# Session 31 trial W: the cpu camera's horizontal field of view 110 deg (was 90; 192x96 kept, f = 67.2 px instead of
# 96) (worktree /tmp/wtW, branch fov110): collect, distill of the shipped teacher, DAgger, acceptance benchmark
set -e
M=/work/main; T=$M/runs/s31/times.txt; P=$M/.venv/bin/python
cd /tmp/wtW
/usr/bin/time -f "collectW %e s" -a -o $T $P -m lbc.cli collect --profile cpu --out $M/runs/s31/dataW --workers 2
/usr/bin/time -f "distillW %e s" -a -o $T $P -m lbc.cli train distill --profile cpu --data $M/runs/s31/dataW \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --out $M/runs/s31/distillW
/usr/bin/time -f "daggerW %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $M/runs/s31/dataW \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --init $M/runs/s31/distillW/model.pt --out $M/runs/s31/daggerW
/usr/bin/time -f "eval_daggerW %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $M/runs/s31/daggerW/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $M/runs/s31/eval_daggerW
echo doneW >> $T

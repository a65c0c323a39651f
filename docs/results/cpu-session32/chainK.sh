#!/bin/bash
# Session 32 trial K: the camera stages also fit the teacher's backbone features (feature_head 1152, feature_weight
# 0.05; worktree /tmp/wtK, branch featK): distill of the shipped teacher on session 27's data, DAgger, benchmark
set -e
M=/work/main; T=$M/runs/s32/times.txt; P=$M/.venv/bin/python
cd /tmp/wtK
/usr/bin/time -f "distillK %e s" -a -o $T $P -m lbc.cli train distill --profile cpu --data $M/runs/s27/dataE \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --out $M/runs/s32/distillK
/usr/bin/time -f "daggerK %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $M/runs/s27/dataE \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --init $M/runs/s32/distillK/model.pt --out $M/runs/s32/daggerK
/usr/bin/time -f "eval_daggerK %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $M/runs/s32/daggerK/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $M/runs/s32/eval_daggerK
echo doneK >> $T

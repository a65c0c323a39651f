#!/bin/bash
# Session 32 trial A: the camera stages also fit the BEV's agent grid (vehicles and pedestrians of the view's BEV
# max-pooled to 12 x 12; feature_head 288, feature_weight 0.05, feature_target bev_agents; worktree /tmp/wtK, branch
# featK): distill of the shipped teacher on session 27's data, DAgger, benchmark; starts after K's held-out seeds
set -e
M=/work/main; T=$M/runs/s32/times.txt; P=$M/.venv/bin/python
until grep -q doneK23 $T; do sleep 10; done
cd /tmp/wtK
/usr/bin/time -f "distillA %e s" -a -o $T $P -m lbc.cli train distill --profile cpu --data $M/runs/s27/dataE \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --out $M/runs/s32/distillA
/usr/bin/time -f "daggerA %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $M/runs/s27/dataE \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --init $M/runs/s32/distillA/model.pt --out $M/runs/s32/daggerA
/usr/bin/time -f "eval_daggerA %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $M/runs/s32/daggerA/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $M/runs/s32/eval_daggerA
echo doneA >> $T

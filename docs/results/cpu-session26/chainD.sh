#!/bin/bash
# Session 26 trial D: the camera net's projection with its virtual camera 4 m behind the ego origin, as the
# official code (worktree /tmp/wtD: cpu camera_net projection_behind_ego_m=4.0), camera level; session 25's expert
# data (pitch 0), distill of the shipped teacher, DAgger, acceptance benchmark. Runs after trial C.
while pgrep -f chainC.sh > /dev/null; do sleep 20; done
set -e
M=/work/main; T=$M/runs/s26/times.txt; P=$M/.venv/bin/python
cd /tmp/wtD
/usr/bin/time -f "distillD %e s" -a -o $T $P -m lbc.cli train distill --profile cpu --data $M/runs/s25/data \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --out $M/runs/s26/distillD
/usr/bin/time -f "daggerD %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $M/runs/s25/data \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --init $M/runs/s26/distillD/model.pt --out $M/runs/s26/daggerD
/usr/bin/time -f "eval_daggerD %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $M/runs/s26/daggerD/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $M/runs/s26/eval_daggerD

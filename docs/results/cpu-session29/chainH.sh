#!/bin/bash
# Session 29 trial H: pedestrians drawn with a pose in the camera (worktree /tmp/wtH at the pedfig branch), the cpu
# profile otherwise as shipped: collect, distill of the shipped teacher, DAgger, acceptance benchmark
set -e
M=/work/main; T=$M/runs/s29/times.txt; P=$M/.venv/bin/python
cd /tmp/wtH
/usr/bin/time -f "collectH %e s" -a -o $T $P -m lbc.cli collect --profile cpu --out $M/runs/s29/dataH --workers 2
/usr/bin/time -f "distillH %e s" -a -o $T $P -m lbc.cli train distill --profile cpu --data $M/runs/s29/dataH \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --out $M/runs/s29/distillH
/usr/bin/time -f "daggerH %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $M/runs/s29/dataH \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --init $M/runs/s29/distillH/model.pt --out $M/runs/s29/daggerH
/usr/bin/time -f "eval_daggerH %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $M/runs/s29/daggerH/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $M/runs/s29/eval_daggerH
echo doneH >> $T

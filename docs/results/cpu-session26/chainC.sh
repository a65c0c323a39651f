#!/bin/bash
# Session 26 trial C: the cpu profile's camera pitched -10 deg (worktree /tmp/wtC), everything else as the profile:
# collect, distill of the shipped teacher, DAgger, acceptance benchmark
set -e
M=/work/main; T=$M/runs/s26/times.txt; P=$M/.venv/bin/python
cd /tmp/wtC
/usr/bin/time -f "collectC %e s" -a -o $T $P -m lbc.cli collect --profile cpu --out $M/runs/s26/dataC --workers 2
/usr/bin/time -f "distillC %e s" -a -o $T $P -m lbc.cli train distill --profile cpu --data $M/runs/s26/dataC \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --out $M/runs/s26/distillC
/usr/bin/time -f "daggerC %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $M/runs/s26/dataC \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --init $M/runs/s26/distillC/model.pt --out $M/runs/s26/daggerC
/usr/bin/time -f "eval_daggerC %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $M/runs/s26/daggerC/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $M/runs/s26/eval_daggerC

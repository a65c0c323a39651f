#!/bin/bash
# Session 29 trial H2: pedestrians drawn with a pose in the camera (worktree /tmp/wtH2 at the pedfig branch), as wide
# as the flat billboard from every side (legs 0.2 m wide, 0.1 m from the middle, no side narrowing); the cpu profile
# otherwise as shipped: collect, distill of the shipped teacher, DAgger, acceptance benchmark
set -e
M=/work/main; T=$M/runs/s29/times.txt; P=$M/.venv/bin/python
cd /tmp/wtH2
/usr/bin/time -f "collectH2 %e s" -a -o $T $P -m lbc.cli collect --profile cpu --out $M/runs/s29/dataH2 --workers 2
/usr/bin/time -f "distillH2 %e s" -a -o $T $P -m lbc.cli train distill --profile cpu --data $M/runs/s29/dataH2 \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --out $M/runs/s29/distillH2
/usr/bin/time -f "daggerH2 %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $M/runs/s29/dataH2 \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --init $M/runs/s29/distillH2/model.pt --out $M/runs/s29/daggerH2
/usr/bin/time -f "eval_daggerH2 %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $M/runs/s29/daggerH2/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $M/runs/s29/eval_daggerH2
echo doneH2 >> $T

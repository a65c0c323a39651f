#!/bin/bash
# Session 30 trial B: the cpu profile as shipped, its camera stages (distill, DAgger) trained under bfloat16 autocast
# (worktree /tmp/wtB, branch bf16); session 27's data (dataE), seed 0, and the shipped teacher; the teacher's labels of
# dataE copied from session 27's distillE (the same teacher, data and crop: the same labels)
set -e
M=/work/main; T=$M/runs/s30/times.txt; P=$M/.venv/bin/python
cd /tmp/wtB
/usr/bin/time -f "distillB %e s" -a -o $T $P -m lbc.cli train distill --profile cpu --data $M/runs/s27/dataE \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --out $M/runs/s30/distillB
/usr/bin/time -f "daggerB %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $M/runs/s27/dataE \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --init $M/runs/s30/distillB/model.pt --out $M/runs/s30/daggerB
/usr/bin/time -f "eval_daggerB %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $M/runs/s30/daggerB/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $M/runs/s30/eval_daggerB
echo doneB >> $T

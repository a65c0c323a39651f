#!/bin/bash
# Session 34 trial T5: a 5th DAgger iteration of trial T with half of its draws from the on-policy buffer
# (daggerT5_worktree_edit.diff: T's profile with iterations=5, buffer_share=0.5). runs/s34/daggerT was copied to
# runs/s34/daggerT5 and its config.json given those two values, so that the stage resumes at iteration 5
set -e
M=/work/main; R=$M/runs/s34; T=$R/times.txt; P=$M/.venv/bin/python; TEACHER=$M/docs/results/cpu-session23/privileged/model.pt
cd /tmp/wtT5
/usr/bin/time -f "daggerT5 %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $R/data \
  --teacher $TEACHER --init $R/distill/model.pt --out $R/daggerT5 > $R/daggerT5.log 2>&1
/usr/bin/time -f "eval_daggerT5 %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $R/daggerT5/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 \
  --out $R/eval_daggerT5 > $R/eval_daggerT5.log 2>&1
echo doneT5 >> $T

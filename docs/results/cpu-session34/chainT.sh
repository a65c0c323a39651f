#!/bin/bash
# Session 34 trial T (the control of trial U; started beside U's DAgger, it slowed both ten-fold and was killed in
# its first rollout; run again, from scratch, after U's benchmark: `while ! grep -q doneU times.txt; do sleep 15;
# done; chainT.sh`): DAgger from the worktree of daggerT_worktree_edit.diff (U's rollouts with the paper's mixing schedule) on
# chainTU.sh's data and distilled student, then the acceptance benchmark
set -e
M=/work/main; R=$M/runs/s34; T=$R/times.txt; P=$M/.venv/bin/python; TEACHER=$M/docs/results/cpu-session23/privileged/model.pt
cd /tmp/wtT
/usr/bin/time -f "daggerT %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $R/data \
  --teacher $TEACHER --init $R/distill/model.pt --out $R/daggerT > $R/daggerT.log 2>&1
/usr/bin/time -f "eval_daggerT %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $R/daggerT/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 \
  --out $R/eval_daggerT > $R/eval_daggerT.log 2>&1
echo doneT >> $T

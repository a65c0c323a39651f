#!/bin/bash
# Session 35 trial B: session 34's T (4 x 4000 rollout frames in episodes of at most 500 on "turns" routes, 44,000 draws
# an iteration) with half of every iteration's draws from the on-policy buffer (buffer_share 0.5), from the worktree of
# daggerB_worktree_edit.diff, on session 34's data and distilled student (E's recipe), then the acceptance benchmark
set -e
M=/work/main; R=$M/runs/s35; S=$M/runs/s34; T=$R/times.txt; P=$M/.venv/bin/python; TEACHER=$M/docs/results/cpu-session23/privileged/model.pt
cd /tmp/wtB
/usr/bin/time -f "daggerB %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $S/data \
  --teacher $TEACHER --init $S/distill/model.pt --out $R/daggerB > $R/daggerB.log 2>&1
/usr/bin/time -f "eval_daggerB %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $R/daggerB/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 \
  --out $R/eval_daggerB > $R/eval_daggerB.log 2>&1
echo doneB >> $T

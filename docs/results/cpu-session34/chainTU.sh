#!/bin/bash
# Session 34 trials T and U: E's recipe (the shipped cpu profile) collected and distilled anew, then two DAgger
# stages side by side from worktrees with one profile edit each (daggerT_worktree_edit.diff: 4 x 4,000 rollout
# frames in <= 500-frame episodes whose routes turn within their first 60 m, training held at 44,000 draws an
# iteration; daggerU_worktree_edit.diff: the same, the student driving every frame), then the acceptance benchmark
set -e
M=/work/main; R=$M/runs/s34; T=$R/times.txt; P=$M/.venv/bin/python; TEACHER=$M/docs/results/cpu-session23/privileged/model.pt
cd $M
while pgrep -f "lbc.cli collect --profile cpu --out runs/s34/data" >/dev/null; do sleep 10; done
/usr/bin/time -f "distill %e s" -a -o $T $P -m lbc.cli train distill --profile cpu --data $R/data --teacher $TEACHER \
  --out $R/distill > $R/distill.log 2>&1
for X in T U; do
  (cd /tmp/wt$X && /usr/bin/time -f "dagger$X %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $R/data \
     --teacher $TEACHER --init $R/distill/model.pt --out $R/dagger$X > $R/dagger$X.log 2>&1 && \
   /usr/bin/time -f "eval_dagger$X %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $R/dagger$X/model.pt \
     --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 \
     --out $R/eval_dagger$X > $R/eval_dagger$X.log 2>&1; echo done$X >> $T) &
done
wait

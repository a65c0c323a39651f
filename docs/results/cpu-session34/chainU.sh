#!/bin/bash
# Session 34 trial U alone (this session's machine ran the distillation at ~50 samples/s, a third of session 33's,
# so trial T, the control of chainTU.sh, was not run): after chainTU.sh's collect and distillation, DAgger from the
# worktree of daggerU_worktree_edit.diff (4 x 4,000 rollout frames in <= 500-frame episodes whose routes turn within
# their first 100 m, training held at 44,000 draws an iteration, the student driving every frame), then the
# acceptance benchmark
set -e
M=/work/main; R=$M/runs/s34; T=$R/times.txt; P=$M/.venv/bin/python; TEACHER=$M/docs/results/cpu-session23/privileged/model.pt
while ! grep -q "^distill" $T 2>/dev/null; do sleep 15; done
cd /tmp/wtU
/usr/bin/time -f "daggerU %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $R/data \
  --teacher $TEACHER --init $R/distill/model.pt --out $R/daggerU > $R/daggerU.log 2>&1
/usr/bin/time -f "eval_daggerU %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $R/daggerU/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 \
  --out $R/eval_daggerU > $R/eval_daggerU.log 2>&1
echo doneU >> $T

#!/bin/bash
# Session 35 trial S: the shipped cpu recipe with the camera net's brake head (S_worktree_edit.diff: brake_head=True,
# distill brake_weight=0.1; DAgger as shipped) on session 34's data (= session 27's), from the worktree /tmp/wtS; runs
# after trial B (one torch stage at a time). The teacher's labels of the data are copied from session 34's
# distillation (same teacher, data and crop; the stage recomputes them if its key differs)
set -e
M=/work/main; R=$M/runs/s35; S=$M/runs/s34; T=$R/times.txt; P=$M/.venv/bin/python; TEACHER=$M/docs/results/cpu-session23/privileged/model.pt
while ! grep -q doneB $T 2>/dev/null; do sleep 20; done
cd /tmp/wtS
mkdir -p $R/distillS && cp -n $S/distill/teacher_labels.npz $R/distillS/
/usr/bin/time -f "distillS %e s" -a -o $T $P -m lbc.cli train distill --profile cpu --data $S/data \
  --teacher $TEACHER --out $R/distillS > $R/distillS.log 2>&1
/usr/bin/time -f "daggerS %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $S/data \
  --teacher $TEACHER --init $R/distillS/model.pt --out $R/daggerS > $R/daggerS.log 2>&1
/usr/bin/time -f "eval_daggerS %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $R/daggerS/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 \
  --out $R/eval_daggerS > $R/eval_daggerS.log 2>&1
echo doneS >> $T

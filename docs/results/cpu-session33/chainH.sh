#!/bin/bash
# Session 33 trial H: trial P's expert, data, teacher and distilled student; DAgger with the stop labels of the
# expert's pedestrian guard read on the student's states (worktree /tmp/wtH, stopH_worktree_edit.diff), then the
# acceptance benchmark
set -e
M=/work/main; R=$M/runs/s33; T=$R/times.txt; P=$M/.venv/bin/python
while ! grep -q doneP $T; do sleep 20; done
cd /tmp/wtH
/usr/bin/time -f "daggerH %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $R/dataP \
  --teacher $R/privilegedP/model.pt --init $R/distillP/model.pt --out $R/daggerH
/usr/bin/time -f "eval_daggerH %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $R/daggerH/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $R/eval_daggerH
echo doneH >> $T

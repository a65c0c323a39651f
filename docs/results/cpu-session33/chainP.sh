#!/bin/bash
# Session 33 trial P: the expert's pedestrian guard stops 10 m short of a pedestrian instead of 6 (worktree /tmp/wtP,
# guardP_worktree_edit.diff): collect, privileged, distill, DAgger by the documented cpu commands, then the
# acceptance benchmark of the camera student and the teacher's 3-seed benchmark
set -e
M=/work/main; R=$M/runs/s33; T=$R/times.txt; P=$M/.venv/bin/python
cd /tmp/wtP
/usr/bin/time -f "collectP %e s" -a -o $T $P -m lbc.cli collect --profile cpu --out $R/dataP --workers 2
/usr/bin/time -f "privilegedP %e s" -a -o $T $P -m lbc.cli train privileged --profile cpu --data $R/dataP --out $R/privilegedP
/usr/bin/time -f "distillP %e s" -a -o $T $P -m lbc.cli train distill --profile cpu --data $R/dataP \
  --teacher $R/privilegedP/model.pt --out $R/distillP
/usr/bin/time -f "daggerP %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $R/dataP \
  --teacher $R/privilegedP/model.pt --init $R/distillP/model.pt --out $R/daggerP
/usr/bin/time -f "eval_daggerP %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $R/daggerP/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $R/eval_daggerP
echo doneP >> $T

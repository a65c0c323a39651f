#!/bin/bash
# Session 28 trial F: the camera stages draw pedestrian frames (a pedestrian on the expert's path ahead) three times as
# often (worktree /tmp/wtF, pedF_worktree_edit.diff: TrainConfig.pedestrian_weight=3.0 in the cpu profile's distill
# config, which DAgger trains with too); session 27's data (dataE) and the shipped teacher; the teacher's labels of
# dataE copied from session 27's distillE (the same teacher, data and crop: the same labels, 3 min saved)
set -e
M=/work/main; T=$M/runs/s28/times.txt; P=$M/.venv/bin/python
cd /tmp/wtF
/usr/bin/time -f "distillF %e s" -a -o $T $P -m lbc.cli train distill --profile cpu --data $M/runs/s27/dataE \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --out $M/runs/s28/distillF
/usr/bin/time -f "daggerF %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $M/runs/s27/dataE \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --init $M/runs/s28/distillF/model.pt --out $M/runs/s28/daggerF
/usr/bin/time -f "eval_daggerF %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $M/runs/s28/daggerF/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $M/runs/s28/eval_daggerF
echo doneF >> $T

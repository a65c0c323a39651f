#!/bin/bash
# Session 38: the cpu chain's trainings with the teacher's BEV augmentation widened to the side views' range
# (+-10 deg, +-2 m instead of the paper's +-5 deg, +-5 px = 1 m; teacherW_worktree_edit.diff in the working tree),
# on session 37's data (the README's collect in this world): privileged, its labels of views beside the expert,
# distill, DAgger, then the acceptance benchmarks of the student (2 seeds) and the teacher (3 seeds).
set -e
cd /work/main
R=runs/s38; D=runs/s37/data; T=$R/times.txt; P=.venv/bin/python
export PYTHONPATH=.
t() { local name=$1; shift; local s=$(date +%s); "$@"; echo "$name $(( $(date +%s) - s )) s" >> $T; }
t privilegedW $P -m lbc.cli train privileged --profile cpu --data $D --out $R/privilegedW
t views_W $P docs/results/cpu-session27/teacher_on_views.py --data $D --episodes 12 \
  --teacher $R/privilegedW/model.pt --out docs/results/cpu-session38/teacher_on_views_W.json
t distillW $P -m lbc.cli train distill --profile cpu --data $D --teacher $R/privilegedW/model.pt --out $R/distillW
t daggerW $P -m lbc.cli train dagger --profile cpu --data $D --teacher $R/privilegedW/model.pt \
  --init $R/distillW/model.pt --out $R/daggerW
B="--suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --workers 2 --quiet"
t eval_daggerW $P -m lbc.cli benchmark --agent camera --checkpoint $R/daggerW/model.pt $B --seeds 2 --out $R/eval_daggerW
t eval_privilegedW $P -m lbc.cli benchmark --agent privileged --checkpoint $R/privilegedW/model.pt $B --seeds 3 \
  --out $R/eval_privilegedW
echo done >> $T

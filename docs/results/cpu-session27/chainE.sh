#!/bin/bash
# Session 27 trial E: the cpu profile's side views drawn from +-10 deg, +-2 m (worktree /tmp/wtE, sideE_worktree_edit.diff)
# instead of the teacher's augmentation range (+-5 deg, +-1 m), everything else as the profile: collect, distill of the
# shipped teacher, DAgger, acceptance benchmark
set -e
M=/work/main; T=$M/runs/s27/times.txt; P=$M/.venv/bin/python
while pgrep -f bench_rt.sh > /dev/null; do sleep 10; done
cd /tmp/wtE
/usr/bin/time -f "collectE %e s" -a -o $T $P -m lbc.cli collect --profile cpu --out $M/runs/s27/dataE --workers 2
/usr/bin/time -f "distillE %e s" -a -o $T $P -m lbc.cli train distill --profile cpu --data $M/runs/s27/dataE \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --out $M/runs/s27/distillE
/usr/bin/time -f "daggerE %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $M/runs/s27/dataE \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --init $M/runs/s27/distillE/model.pt --out $M/runs/s27/daggerE
/usr/bin/time -f "eval_daggerE %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $M/runs/s27/daggerE/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $M/runs/s27/eval_daggerE
echo doneE >> $T

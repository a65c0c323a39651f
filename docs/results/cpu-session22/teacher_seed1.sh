#!/bin/bash
# Session 22, from a worktree at 8dabc78 + teacher_seed1.patch (the cpu profile's privileged stage publishing the
# average of its last epoch's weights), after chain.sh: the teacher's recipe with training seed 1 on the chain's
# data; then its published average and its own last weights (raw_from_last.py) on the acceptance routes x 3 seeds.
while pgrep -f chain.sh > /dev/null; do sleep 10; done
set -e
/usr/bin/time -f "privileged_seed1_avg %e s" -a -o runs/s22/times.txt \
  .venv/bin/python -m lbc.cli train privileged --profile cpu --data runs/s22/data --out runs/s22/pv_seed1 --seed 1
.venv/bin/python /work/main/docs/results/cpu-session22/raw_from_last.py runs/s22/pv_seed1 runs/s22/pv_seed1/raw/model.pt
for name in pv_seed1 pv_seed1/raw; do
  tag=$(echo $name | tr / _)
  /usr/bin/time -f "eval_$tag %e s" -a -o runs/s22/times.txt \
    .venv/bin/python -m lbc.cli benchmark --agent privileged --checkpoint runs/s22/$name/model.pt \
    --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 3 --workers 2 \
    --out runs/s22/eval_$tag
done

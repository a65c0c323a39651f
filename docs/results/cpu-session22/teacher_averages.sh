#!/bin/bash
# Session 22, from the worktree /tmp/wt22 (7720dfe + the experiment patch teacher_averages.patch): the cpu teacher's
# recipe trained again on session 21's data (same seed; the patch keeps an EMA (decay 0.999) and a uniform average of
# the last epoch beside the unchanged trajectory and publishes each to its own folder), then each average on the
# acceptance routes x 3 seeds.
set -e
export LBC_EXP_AVG_DIR=runs/s22/pv_avg
/usr/bin/time -f "privileged_avg %e s" -a -o runs/s22/times.txt \
  .venv/bin/python -m lbc.cli train privileged --profile cpu --data runs/s21/data --out runs/s22/pv_avg
unset LBC_EXP_AVG_DIR
for avg in ema999 swa_last_epoch; do
  /usr/bin/time -f "eval_pv_$avg %e s" -a -o runs/s22/times.txt \
    .venv/bin/python -m lbc.cli benchmark --agent privileged --checkpoint runs/s22/pv_avg/$avg/model.pt \
    --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 3 --workers 2 \
    --out runs/s22/eval_pv_$avg
done

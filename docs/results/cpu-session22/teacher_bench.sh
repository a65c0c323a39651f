#!/bin/bash
# Session 22, from the worktree /tmp/wt22 after teacher_averages.sh's training (its EMA benchmark was stopped: the
# EMA's validation L1 was 0.0190 against the raw weights' 0.0109): the last epoch's uniform weight average, then the
# raw weights (= session 21's teacher, bit-identical) with the camera controller's creep, each 25 routes x 3 seeds.
set -e
/usr/bin/time -f "eval_pv_swa_last_epoch %e s" -a -o runs/s22/times.txt \
  .venv/bin/python -m lbc.cli benchmark --agent privileged --checkpoint runs/s22/pv_avg/swa_last_epoch/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 3 --workers 2 \
  --out runs/s22/eval_pv_swa_last_epoch
/usr/bin/time -f "eval_pv_s21_creep45 %e s" -a -o runs/s22/times.txt \
  .venv/bin/python -m lbc.cli benchmark --agent privileged --checkpoint runs/s21/privileged/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 3 --workers 2 \
  --controller creep_after_s=45 --out runs/s22/eval_pv_s21_creep45

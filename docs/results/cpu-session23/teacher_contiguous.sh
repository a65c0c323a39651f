#!/bin/bash
# Session 23, from a worktree at 5f73c0e + contiguous.patch (training in PyTorch's default layout, as before
# 391898d): the cpu teacher recipe, seed 0, on the expert data of sessions 12-22 (byte-identical collections);
# its weights against session 12's teacher (same recipe and data, two threads, contiguous layout); then the
# acceptance benchmark (25 town01 routes x 3 seeds).
set -e
/usr/bin/time -f "privileged_contiguous %e s" -a -o runs/s23/times.txt \
  .venv/bin/python -m lbc.cli train privileged --profile cpu --data runs/cpu/data --out runs/s23/pv_contiguous
.venv/bin/python /work/main/docs/results/cpu-session23/same_weights.py runs/s23/pv_contiguous/model.pt \
  /work/main/docs/results/cpu-session12/privileged/model.pt
/usr/bin/time -f "eval_pv_contiguous %e s" -a -o runs/s23/times.txt \
  .venv/bin/python -m lbc.cli benchmark --agent privileged --checkpoint runs/s23/pv_contiguous/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 3 --workers 2 \
  --out runs/s23/eval_pv_contiguous

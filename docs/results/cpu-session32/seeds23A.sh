#!/bin/bash
# Session 32: held-out seeds 2-3 of trial A (agent grid), added to a copy of its 2-seed folder (the benchmark resumes it)
set -e
M=/work/main; T=$M/runs/s32/times.txt; P=$M/.venv/bin/python
cd $M
cp -r $M/runs/s32/eval_daggerA $M/runs/s32/eval_daggerA_4seeds
/usr/bin/time -f "eval_daggerA seeds 2-3 %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --suite nocrash \
  --tasks regular --town town01 --weathers train --weather-mode cycle --workers 2 --quiet --seeds 4 \
  --checkpoint $M/runs/s32/daggerA/model.pt --out $M/runs/s32/eval_daggerA_4seeds
echo doneA23 >> $T

#!/bin/bash
# Session 29: a second training of the shipped student's DAgger stage (session 27's E: its data dataE and distilled
# student distillE, the shipped teacher), seed 1 instead of 0 (data order, augmentation, validation split, rollouts),
# code of main (e922b6d); then the acceptance benchmark
set -e
M=/work/main; T=$M/runs/s29/times.txt; P=$M/.venv/bin/python
cd /tmp/wtMain
/usr/bin/time -f "daggerE1 %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $M/runs/s27/dataE --seed 1 \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --init $M/runs/s27/distillE/model.pt --out $M/runs/s29/daggerE1
/usr/bin/time -f "eval_daggerE1 %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $M/runs/s29/daggerE1/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $M/runs/s29/eval_daggerE1
echo doneE1 >> $T

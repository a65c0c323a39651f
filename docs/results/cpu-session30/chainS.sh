#!/bin/bash
# Session 30: the acceptance benchmark of a weight average ("soup", weight_soup.py) of the shipped student (session 27's
# daggerE) and the second training of its DAgger stage (session 29's daggerE1, seed 1): both from one distilled
# student (distillE); main's code (1613e9f)
set -e
M=/work/main; T=$M/runs/s30/times.txt; P=$M/.venv/bin/python
until grep -q doneB $T; do sleep 10; done
cd $M
$P docs/results/cpu-session30/weight_soup.py runs/s30/soupE_E1.pt runs/s27/daggerE/model.pt runs/s29/daggerE1/model.pt
/usr/bin/time -f "eval_soupE_E1 %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $M/runs/s30/soupE_E1.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $M/runs/s30/eval_soupE_E1
echo doneS >> $T

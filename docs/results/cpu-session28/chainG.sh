#!/bin/bash
# Session 28 trial G: DAgger draws junction passages (a junction's command while moving) twice as often (worktree
# /tmp/wtG, juncG_worktree_edit.diff: TrainConfig.junction_weight=2.0 in the cpu profile's distill config, which DAgger
# trains with), from session 27's distilled student (distillE, uniform draws) on its data and the shipped teacher
set -e
M=/work/main; T=$M/runs/s28/times.txt; P=$M/.venv/bin/python
cd /tmp/wtG
/usr/bin/time -f "daggerG %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $M/runs/s27/dataE \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --init $M/runs/s27/distillE/model.pt --out $M/runs/s28/daggerG
/usr/bin/time -f "eval_daggerG %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $M/runs/s28/daggerG/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $M/runs/s28/eval_daggerG
echo doneG >> $T

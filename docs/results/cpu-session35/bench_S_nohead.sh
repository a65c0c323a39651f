#!/bin/bash
# Session 35: trial S's student driven with its brake head ignored (brake_head_threshold=1.0: the controller brakes
# on its waypoints alone), the acceptance command otherwise
set -e
M=/work/main; R=$M/runs/s35; T=$R/times.txt; P=$M/.venv/bin/python
cd $M
/usr/bin/time -f "eval_daggerS_nohead %e s" -a -o $T $P -m lbc.cli benchmark --agent camera \
  --checkpoint $R/daggerS/model.pt --controller brake_head_threshold=1.0 --suite nocrash --tasks regular --town town01 \
  --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $R/eval_daggerS_nohead > $R/eval_daggerS_nohead.log 2>&1
echo doneSnohead >> $T

#!/bin/bash
# Session 30 trial R: the cpu profile's camera at 256x128 (f = 128 px; was 192x96) and the camera stages trained
# under bfloat16 autocast (worktree /tmp/wtR, branch res256): collect, distill of the shipped teacher, DAgger,
# acceptance benchmark
set -e
M=/work/main; T=$M/runs/s30/times.txt; P=$M/.venv/bin/python
cd /tmp/wtR
/usr/bin/time -f "collectR %e s" -a -o $T $P -m lbc.cli collect --profile cpu --out $M/runs/s30/dataR --workers 2
/usr/bin/time -f "distillR %e s" -a -o $T $P -m lbc.cli train distill --profile cpu --data $M/runs/s30/dataR \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --out $M/runs/s30/distillR
/usr/bin/time -f "daggerR %e s" -a -o $T $P -m lbc.cli train dagger --profile cpu --data $M/runs/s30/dataR \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --init $M/runs/s30/distillR/model.pt --out $M/runs/s30/daggerR
/usr/bin/time -f "eval_daggerR %e s" -a -o $T $P -m lbc.cli benchmark --agent camera --checkpoint $M/runs/s30/daggerR/model.pt \
  --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out $M/runs/s30/eval_daggerR
echo doneR >> $T

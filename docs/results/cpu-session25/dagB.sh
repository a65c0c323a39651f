#!/bin/bash
# Session 25 variant B (A + distill.lateral_weight=2.0, used by DAgger only): DAgger from runs/s25/distill with the worktree /tmp/wtB profile
# (frames_per_iteration=4000, max_episode_frames=500, samples_per_iteration=44_000), then the acceptance benchmark
# (run alone, after variant A and its benchmark)
set -e
M=/work/main; T=$M/runs/s25/times.txt
cd /tmp/wtB
/usr/bin/time -f "daggerB %e s" -a -o $T \
$M/.venv/bin/python -m lbc.cli train dagger --profile cpu --data $M/runs/s25/data \
  --teacher $M/docs/results/cpu-session23/privileged/model.pt --init $M/runs/s25/distill/model.pt --out $M/runs/s25/daggerB
cd $M
/usr/bin/time -f "eval_daggerB %e s" -a -o $T \
.venv/bin/python -m lbc.cli benchmark --agent camera --checkpoint runs/s25/daggerB/model.pt --suite nocrash --tasks regular \
  --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out runs/s25/eval_daggerB

#!/bin/bash
cd /tmp/wt_frame
s=$(date +%s)
.venv/bin/python -m lbc.cli train dagger --profile cpu --data runs/cpu/data --out runs/s19/dagger_frame --teacher docs/results/cpu-session12/privileged/model.pt --init docs/results/cpu-session14/dagger4/model.pt --workers 1 --quiet
echo "dagger_frame $(( $(date +%s) - s )) s" >> runs/s19/times.txt
s=$(date +%s)
.venv/bin/python -m lbc.cli benchmark --agent camera --checkpoint runs/s19/dagger_frame/model.pt --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 1 --out runs/s19/eval_camera_dagger_frame --quiet
echo "eval_dagger_frame $(( $(date +%s) - s )) s" >> runs/s19/times.txt

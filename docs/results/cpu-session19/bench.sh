#!/bin/bash
# usage: bench.sh NAME [--controller K=V ...]
name=$1; shift
s=$(date +%s)
lbc benchmark --agent camera --checkpoint docs/results/cpu-session14/dagger4/model.pt --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out runs/s19/eval_camera_$name --quiet "$@"
echo "$name $(( $(date +%s) - s )) s" >> runs/s19/times.txt

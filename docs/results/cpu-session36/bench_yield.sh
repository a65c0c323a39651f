#!/bin/bash
# Session 36: the shipped agents on the acceptance routes in the world where pedestrians yield to the ego (the default
# since a67763b; its rule as of d276dc9, with the 10 s patience). Wall times into runs/s36/times.txt.
set -e
cd /work/main
B=".venv/bin/python -m lbc.cli benchmark --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --workers 2 --quiet"
t() { local s=$(date +%s); "$@"; echo "$(basename "${@: -1}") $(( $(date +%s) - s )) s" >> runs/s36/times.txt; }
t $B --agent camera --checkpoint docs/results/cpu-session27/daggerE/model.pt --seeds 2 --out runs/s36/eval_E
t $B --agent privileged --checkpoint docs/results/cpu-session23/privileged/model.pt --seeds 3 --out runs/s36/eval_teacher
t $B --agent autopilot --seeds 3 --out runs/s36/eval_autopilot

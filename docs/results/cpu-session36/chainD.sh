#!/bin/bash
# Session 36: the shipped recipe's DAgger stage in the world where pedestrians yield to the ego, from session 34's
# distilled student (E's recipe on E's data and teacher), then the acceptance command. Runs after bench_yield.sh.
set -e
cd /work/main
while pgrep -f bench_yield.sh > /dev/null; do sleep 10; done
t() { local s=$(date +%s); "$@"; echo "$(basename "${@: -1}") $(( $(date +%s) - s )) s" >> runs/s36/times.txt; }
t .venv/bin/python -m lbc.cli train dagger --profile cpu --data runs/s34/data \
  --teacher docs/results/cpu-session23/privileged/model.pt --init runs/s34/distill/model.pt --out runs/s36/daggerD
t .venv/bin/python -m lbc.cli benchmark --agent camera --checkpoint runs/s36/daggerD/model.pt --suite nocrash \
  --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --quiet --out runs/s36/eval_daggerD
# the shipped student's held-out seeds 2-3 in this world (the acceptance folder extended to 4 seeds)
t .venv/bin/python -m lbc.cli benchmark --agent camera --checkpoint docs/results/cpu-session27/daggerE/model.pt --suite nocrash \
  --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 4 --workers 2 --quiet --out runs/s36/eval_E

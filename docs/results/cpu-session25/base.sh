#!/bin/bash
# Session 25: expert data and the distilled student of the session-23 teacher, by the README's commands
set -e
T=runs/s25/times.txt
/usr/bin/time -f "collect %e s" -a -o $T \
.venv/bin/python -m lbc.cli collect --profile cpu --out runs/s25/data --workers 2
/usr/bin/time -f "distill %e s" -a -o $T \
.venv/bin/python -m lbc.cli train distill --profile cpu --data runs/s25/data \
  --teacher docs/results/cpu-session23/privileged/model.pt --out runs/s25/distill

#!/bin/bash
# as run from a worktree at 6a562d1 (session 21's start), alone on the machine: the first two stages of the cpu
# chain from scratch by the documented commands, timed
/usr/bin/time -f "collect %e s" -a -o runs/s21/times.txt \
.venv/bin/python -m lbc.cli collect --profile cpu --out runs/s21/data --workers 2
/usr/bin/time -f "privileged %e s" -a -o runs/s21/times.txt \
.venv/bin/python -m lbc.cli train privileged --profile cpu --data runs/s21/data --out runs/s21/privileged

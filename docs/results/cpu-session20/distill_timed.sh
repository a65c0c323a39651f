#!/bin/bash
# as run from the session-20 worktree at 1bbf5d9 (channels-last training), alone on the machine: the profile's
# distillation stage by the documented command, timed (its student is not benchmarked: no DAgger followed)
/usr/bin/time -f "distill (channels-last) %e s" -a -o runs/s20/times.txt \
.venv/bin/python -m lbc.cli train distill --profile cpu --data runs/cpu/data --out runs/s20/distill \
  --teacher docs/results/cpu-session14/privileged/model.pt

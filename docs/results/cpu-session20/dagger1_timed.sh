#!/bin/bash
# as run from a worktree at 71a67c2 with dagger1_worktree_edit.diff (iterations=1), after the clean-clone test run:
# one DAgger iteration (channels-last training) from this session's distilled student, timed
while pgrep -f "pytest -q" > /dev/null; do sleep 10; done
/usr/bin/time -f "dagger, 1 iteration (channels-last) %e s" -a -o runs/s20/times.txt \
.venv/bin/python -m lbc.cli train dagger --profile cpu --data runs/cpu/data --out runs/s20/dagger1 \
  --teacher docs/results/cpu-session14/privileged/model.pt --init runs/s20/distill/model.pt

#!/bin/bash
# as run from the worktree of dagger1_timed.sh (its edit touches only the DAgger iterations), after it, alone: the
# profile's privileged stage by the documented command, timed (its teacher is not benchmarked)
while pgrep -f dagger1_timed.sh > /dev/null; do sleep 10; done
/usr/bin/time -f "privileged (channels-last) %e s" -a -o runs/s20/times.txt \
.venv/bin/python -m lbc.cli train privileged --profile cpu --data runs/cpu/data --out runs/s20/privileged

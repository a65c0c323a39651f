#!/bin/bash
# Session 22, from a worktree at c562b01 (moved there from 7720dfe before any stage began; no stage computes otherwise), alone on the machine after
# teacher_bench.sh: the cpu chain from scratch by the README's commands, timed; then the camera student's acceptance
# benchmark (the chain's teacher is checked for bit-identity with session 21's, whose benchmark it would repeat).
while pgrep -f teacher_bench.sh > /dev/null; do sleep 5; done
set -e
/usr/bin/time -f "collect %e s" -a -o runs/s22/times.txt \
.venv/bin/python -m lbc.cli collect --profile cpu --out runs/s22/data --workers 2
/usr/bin/time -f "privileged %e s" -a -o runs/s22/times.txt \
.venv/bin/python -m lbc.cli train privileged --profile cpu --data runs/s22/data --out runs/s22/privileged
/usr/bin/time -f "distill %e s" -a -o runs/s22/times.txt \
.venv/bin/python -m lbc.cli train distill --profile cpu --data runs/s22/data --teacher runs/s22/privileged/model.pt \
  --out runs/s22/distill
/usr/bin/time -f "dagger %e s" -a -o runs/s22/times.txt \
.venv/bin/python -m lbc.cli train dagger --profile cpu --data runs/s22/data --teacher runs/s22/privileged/model.pt \
  --init runs/s22/distill/model.pt --out runs/s22/dagger
/usr/bin/time -f "eval_camera %e s" -a -o runs/s22/times.txt \
.venv/bin/python -m lbc.cli benchmark --agent camera --checkpoint runs/s22/dagger/model.pt --suite nocrash \
  --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out runs/s22/eval_camera

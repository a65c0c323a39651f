#!/bin/bash
# Session 23 (second try, on a fresh machine), from /work/main at b216b48 (signals: one incoming road green at a
# time): the cpu chain, alone on the machine, from scratch by the README's commands, timed; then the acceptance benchmarks
# of its teacher (3 seeds) and student (2 seeds), then the shipped teacher and student on the new signals, then the
# autopilot (the test suite and a clean-clone .ci/run ran beside the first two benchmarks).
while pgrep -f teacher_contiguous.sh > /dev/null; do sleep 5; done
set -e
T=runs/s23/times.txt
/usr/bin/time -f "collect %e s" -a -o $T \
.venv/bin/python -m lbc.cli collect --profile cpu --out runs/s23/data --workers 2
/usr/bin/time -f "privileged %e s" -a -o $T \
.venv/bin/python -m lbc.cli train privileged --profile cpu --data runs/s23/data --out runs/s23/privileged
/usr/bin/time -f "distill %e s" -a -o $T \
.venv/bin/python -m lbc.cli train distill --profile cpu --data runs/s23/data --teacher runs/s23/privileged/model.pt \
  --out runs/s23/distill
/usr/bin/time -f "dagger %e s" -a -o $T \
.venv/bin/python -m lbc.cli train dagger --profile cpu --data runs/s23/data --teacher runs/s23/privileged/model.pt \
  --init runs/s23/distill/model.pt --out runs/s23/dagger
bench() {  # NAME AGENT CHECKPOINT SEEDS
  /usr/bin/time -f "eval_$1 %e s" -a -o $T \
  .venv/bin/python -m lbc.cli benchmark --agent $2 ${3:+--checkpoint $3} --suite nocrash --tasks regular --town town01 \
    --weathers train --weather-mode cycle --seeds $4 --workers 2 --out runs/s23/eval_$1
}
bench pv privileged runs/s23/privileged/model.pt 3
bench camera camera runs/s23/dagger/model.pt 2
bench pv_shipped privileged docs/results/cpu-session14/privileged/model.pt 3
bench camera_shipped camera docs/results/cpu-session14/dagger4/model.pt 2
bench autopilot autopilot "" 3

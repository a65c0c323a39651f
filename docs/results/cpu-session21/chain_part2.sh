#!/bin/bash
# as run from the worktree of chain_part1.sh, right after it, alone on the machine: the camera stages of the cpu
# chain by the documented commands, timed, then the acceptance benchmark of both agents. The worktree was moved to
# 0a4f502 (the teacher labels each frame once) while chain_part1.sh's privileged stage ran, before this script's
# first stage began (the privileged stage computes the same at both commits; its process had loaded 6a562d1)
while pgrep -f chain_part1.sh > /dev/null; do sleep 5; done
/usr/bin/time -f "distill %e s" -a -o runs/s21/times.txt \
.venv/bin/python -m lbc.cli train distill --profile cpu --data runs/s21/data --teacher runs/s21/privileged/model.pt \
  --out runs/s21/distill
/usr/bin/time -f "dagger %e s" -a -o runs/s21/times.txt \
.venv/bin/python -m lbc.cli train dagger --profile cpu --data runs/s21/data --teacher runs/s21/privileged/model.pt \
  --init runs/s21/distill/model.pt --out runs/s21/dagger
/usr/bin/time -f "eval_camera %e s" -a -o runs/s21/times.txt \
.venv/bin/python -m lbc.cli benchmark --agent camera --checkpoint runs/s21/dagger/model.pt --suite nocrash \
  --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 2 --workers 2 --out runs/s21/eval_camera
/usr/bin/time -f "eval_pv %e s" -a -o runs/s21/times.txt \
.venv/bin/python -m lbc.cli benchmark --agent privileged --checkpoint runs/s21/privileged/model.pt --suite nocrash \
  --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 3 --workers 2 --out runs/s21/eval_pv

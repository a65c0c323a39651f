#!/bin/bash
# Session 27: seeds 2 and 3 of the acceptance plan (held out from every choice this session made) for trial E's student
# and the shipped one, added to copies of their 2-seed folders (a benchmark folder resumes to more seeds)
PY=/work/main/.venv/bin/python
OUT=/work/main/runs/s27
cd /work/main
B="--agent camera --suite nocrash --tasks regular --town town01 --weathers train --weather-mode cycle --seeds 4 --workers 2 --quiet"
t0=$(date +%s)
$PY -m lbc.cli benchmark $B --checkpoint /work/main/runs/s27/daggerE/model.pt --out $OUT/eval_daggerE_4seeds
echo "eval_daggerE seeds 2-3 $(( $(date +%s)-t0 )) s" >> $OUT/times.txt
t0=$(date +%s)
$PY -m lbc.cli benchmark $B --checkpoint docs/results/cpu-session14/dagger4/model.pt --out $OUT/eval_shipped_4seeds
echo "eval_shipped seeds 2-3 $(( $(date +%s)-t0 )) s" >> $OUT/times.txt

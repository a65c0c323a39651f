#!/bin/bash
# Session 30: training speed, float32 against bfloat16, alone on the 2 cores after the benchmarks: the bare step
# (bf16_step_speed.py, twice), then `lbc bench train` on session 27's data at each precision, interleaved, twice;
# run from the landing worktree (/tmp/wtL), whose lbc has --precision
M=/work/main; P=$M/.venv/bin/python; D=$M/docs/results/cpu-session30
until grep -q doneS $M/runs/s30/times.txt; do sleep 10; done
cd /tmp/wtL
for i in 1 2; do PYTHONPATH=/tmp/wtL $P $D/bf16_step_speed.py >> $D/bf16_step_speed.txt; done
for i in 1 2; do for p in fp32 bf16; do
  $P -m lbc.cli bench train --profile cpu --data $M/runs/s27/dataE --precision $p --json >> $D/bench_train_precision.jsonl
done; done
echo doneAB >> $M/runs/s30/times.txt

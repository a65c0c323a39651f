#!/bin/bash
# session 7 DAgger experiment: the student drives 3 s blocks, 500-frame rollout episodes, 4,000 frames, 30 % buffer draws
set -e
cd /tmp/wt; R=/work/main/runs
export PYTHONPATH=/tmp/wt
L="python -m lbc.cli"
date
$L train dagger --profile cpu --data $R/repro6/data --teacher $R/repro6/privileged/model.pt \
   --init $R/repro6/distill/model.pt --out $R/s7/dagger_blocks
date
for spec in "town01 train" "town02 test"; do set -- $spec
  $L benchmark --agent camera --checkpoint $R/s7/dagger_blocks/model.pt --suite nocrash --tasks regular \
     --town $1 --weathers $2 --weather-mode cycle --seeds 3 --routes 10 --workers 2 --quiet \
     --out $R/s7/eval/blocks_nocrash_${1}_$2_regular
  date
done

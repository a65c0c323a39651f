#!/bin/bash
# Session 24 (fourth try), after chain.sh: where each agent drives in the route's turns (turn_offsets.py, 1 seed,
# two processes at a time), and whether the tracker change moved the expert data (6 episodes collected by the code
# before 3705fe4 and after, compared file by file)
set -e
PY=/work/main/.venv/bin/python
OUT=/work/main/runs/s24
S=docs/results/cpu-session24/turn_offsets.py
cd /work/main
t0=$(date +%s)
$PY $S --agent camera --checkpoint docs/results/cpu-session14/dagger4/model.pt --seeds 1 --out $OUT/offsets_camera.json > $OUT/offsets_camera.log 2>&1 &
$PY $S --agent privileged --checkpoint docs/results/cpu-session23/privileged/model.pt --seeds 1 --out $OUT/offsets_privileged.json > $OUT/offsets_privileged.log 2>&1
wait
$PY $S --agent autopilot --seeds 1 --out $OUT/offsets_autopilot.json > $OUT/offsets_autopilot.log 2>&1
echo "offsets $(( $(date +%s)-t0 )) s" >> $OUT/times.txt
t0=$(date +%s)
$PY -m lbc.cli collect --episodes 6 --workers 2 --quiet --out $OUT/collect_new
cd /tmp/wt23 && $PY -m lbc.cli collect --episodes 6 --workers 2 --quiet --out $OUT/collect_old
echo "collect_new_old $(( $(date +%s)-t0 )) s" >> $OUT/times.txt
echo done2 >> $OUT/times.txt
# added after the runs above: the student's waypoints against its teacher's on the states the student drives
cd /work/main
t0=$(date +%s)
$PY $S --agent camera --checkpoint docs/results/cpu-session14/dagger4/model.pt --teacher docs/results/cpu-session23/privileged/model.pt --seeds 1 --out $OUT/waypoints_camera_vs_teacher.json > $OUT/waypoints_camera_vs_teacher.log 2>&1
echo "waypoints_camera_vs_teacher $(( $(date +%s)-t0 )) s" >> $OUT/times.txt
# added last: 30 held-out expert episodes (base seed 24; the training data's is 0), the student's waypoints against
# the teacher's on the expert's own turn frames
t0=$(date +%s)
$PY -m lbc.cli collect --episodes 30 --workers 2 --seed 24 --quiet --out $OUT/heldout
$PY docs/results/cpu-session24/expert_frame_turns.py --data $OUT/heldout --student docs/results/cpu-session14/dagger4/model.pt --teacher docs/results/cpu-session23/privileged/model.pt --out $OUT/expert_frame_turns.json
echo "heldout_expert_frame_turns $(( $(date +%s)-t0 )) s" >> $OUT/times.txt

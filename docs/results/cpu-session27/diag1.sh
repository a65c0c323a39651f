#!/bin/bash
# Session 27: does the camera controller itself drive the turns inside? The teacher driven with every field of the
# camera controller, and the shipped student with RIGHT's lateral kp 1.0 (the teacher's), 1 seed each, in parallel
PY=/work/main/.venv/bin/python
OUT=/work/main/runs/s27
S=docs/results/cpu-session24/turn_offsets.py
cd /work/main
t0=$(date +%s)
CAM="--controller waypoint_index.1=4 --controller waypoint_index.2=3 --controller lateral.1.ki=0.2 --controller lateral.2.kp=1.4 --controller lateral.3.kp=2.0 --controller lateral.4.kp=2.0 --controller lateral.4.ki=0.5 --controller speed.kp=0.8 --controller speed.ki=0.08 --controller speed.kd=0.0 --controller creep_after_s=50"
$PY $S --agent privileged --checkpoint docs/results/cpu-session23/privileged/model.pt $CAM --seeds 1 --out $OUT/offsets_privileged_camctl.json > $OUT/offsets_privileged_camctl.log 2>&1 &
$PY $S --agent camera --checkpoint docs/results/cpu-session14/dagger4/model.pt --controller lateral.2.kp=1.0 --seeds 1 --out $OUT/offsets_camera_r10.json > $OUT/offsets_camera_r10.log 2>&1
wait
echo "diag1 $(( $(date +%s)-t0 )) s" >> $OUT/times.txt

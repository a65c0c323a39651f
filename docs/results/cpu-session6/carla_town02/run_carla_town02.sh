#!/bin/bash
# CARLA Town02 (shared net) as test town: the reproduction's agents (trained on town01), test weathers, cpu quick plan
cd /work/main
T=../shared/carla-towns/Town02.net.xml
R=runs/repro6
for s in nocrash corl2017; do
  lbc benchmark --agent autopilot --suite $s --town $T --weathers test --seeds 1 --routes 10 --weather-mode cycle --workers 2 --quiet --out runs/carla6/${s}_Town02_test_AT
  lbc benchmark --agent privileged --checkpoint $R/privileged/model.pt --suite $s --town $T --weathers test --seeds 1 --routes 10 --weather-mode cycle --workers 2 --quiet --out runs/carla6/${s}_Town02_test_PV
  lbc benchmark --agent camera --checkpoint $R/dagger/model.pt --suite $s --town $T --weathers test --seeds 1 --routes 10 --weather-mode cycle --workers 2 --quiet --out runs/carla6/${s}_Town02_test_LBC
  lbc benchmark --agent direct --checkpoint $R/direct/model.pt --suite $s --town $T --weathers test --seeds 1 --routes 10 --weather-mode cycle --workers 2 --quiet --out runs/carla6/${s}_Town02_test_direct
done
lbc report runs/carla6/*_Town02_test_* --out runs/carla6/report

"""On the last kept frames before each collision of a DAgger buffer (frames the stage trained on): the target speed
(mean waypoint gap / gap time, what the controller drives to; below 1 m/s it brakes) of the commanded branch, as the
teacher labels it from the BEV and as each student predicts it from the image.
Usage: python fit_on_buffer.py BUFFER_EPISODES_DIR TEACHER_CKPT NAME=STUDENT_CKPT... [--last N]"""
import json
import sys
from pathlib import Path

import numpy as np

from lbc.agents.control import target_speed_mps
from lbc.agents.learned import load_learned_agent
from lbc.data.episodes import Episode

args = [a for a in sys.argv[1:] if not a.startswith("--")]
last = int(sys.argv[sys.argv.index("--last") + 1]) if "--last" in sys.argv else 20
if "--last" in sys.argv:
    args.remove(str(last))
buffer, teacher_ckpt, students = Path(args[0]), Path(args[1]), [a.split("=", 1) for a in args[2:]]
teacher = load_learned_agent("privileged", teacher_ckpt)
agents = {name: load_learned_agent("camera", Path(ckpt)) for name, ckpt in students}
rows = []
for d in sorted(buffer.iterdir()):
    meta = json.loads((d / "meta.json").read_text())
    if meta.get("end") != "collision":
        continue
    ep = Episode(d)
    for i in range(max(0, len(ep) - last), len(ep)):
        obs = {"bev": ep.bev(i), "rgb": ep.rgb(i), "speed_mps": np.array([ep["speed_mps"][i]], np.float32),
               "command": int(ep["command"][i])}
        row = {"episode": d.name, "frames_to_end": len(ep) - 1 - i, "command": obs["command"],
               "speed_mps": round(float(obs["speed_mps"][0]), 2),
               "teacher_mps": round(target_speed_mps(teacher.waypoints(obs)), 2)}
        for name, agent in agents.items():
            agent.reset()  # single images (frames = 1): no history to keep
            allb = agent.predict_all(agent.stacked_input(obs["rgb"]), float(obs["speed_mps"][0]))
            row[name + "_mps"] = round(target_speed_mps(agent.projection.image_norm_to_ego(
                allb[obs["command"] - 1]).numpy()), 2)
        rows.append(row)
summary = {}
for key in ["teacher_mps"] + [n + "_mps" for n in agents]:
    v = np.array([r[key] for r in rows])
    summary[key] = {"mean": round(float(v.mean()), 2), "share_below_1mps": round(float((v < 1.0).mean()), 3)}
stops = [r for r in rows if r["teacher_mps"] < 1.0]
agree = {n: round(float(np.mean([r[n + "_mps"] < 1.0 for r in stops])), 3) if stops else None for n in agents}
print(json.dumps({"frames": len(rows), "teacher_stop_frames": len(stops), "students_stop_where_teacher_stops": agree,
                  "summary": summary, "rows": rows}, indent=0))

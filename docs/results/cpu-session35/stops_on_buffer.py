"""Where the teacher asks to stop, does the student? On the last kept frames before each collision of a DAgger buffer:
the commanded branch's target speed as the teacher labels it from the BEV (below the 1 m/s brake threshold: a stop),
and for each camera student whether its controller would brake there: its waypoints' target speed below the threshold,
or (a net with a brake head) the head's stop probability above the controller's ``brake_head_threshold``.
Usage: python stops_on_buffer.py BUFFER_EPISODES_DIR TEACHER_CKPT NAME=STUDENT_CKPT... [--last N]"""
import argparse
import json
from pathlib import Path

import numpy as np

from lbc.agents.control import target_speed_mps
from lbc.agents.learned import CameraAgent, load_learned_agent
from lbc.data.episodes import Episode


def student_view(agent: CameraAgent, rgb: np.ndarray, speed_mps: float, command: int) -> tuple[float, float]:
    """The target speed of ``agent``'s commanded branch and its brake head's stop probability (0 without one)."""
    agent.reset()
    allb, stop = agent.predict_heads(agent.stacked_input(rgb), speed_mps)
    target = target_speed_mps(agent.projection.image_norm_to_ego(allb[command - 1]).numpy())
    return target, 0.0 if stop is None else float(stop[command - 1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("buffer", type=Path)
    ap.add_argument("teacher", type=Path)
    ap.add_argument("students", nargs="+", metavar="NAME=CKPT")
    ap.add_argument("--last", type=int, default=20)
    args = ap.parse_args()
    teacher = load_learned_agent("privileged", args.teacher)
    agents = {name: load_learned_agent("camera", Path(c)) for name, c in (s.split("=", 1) for s in args.students)}
    rows = []
    for d in sorted(args.buffer.iterdir()):
        meta = json.loads((d / "meta.json").read_text())
        if meta.get("end") != "collision":
            continue
        ep = Episode(d)
        for i in range(max(0, len(ep) - args.last), len(ep)):
            speed, command = float(ep["speed_mps"][i]), int(ep["command"][i])
            obs = {"bev": ep.bev(i), "speed_mps": np.array([speed], np.float32), "command": command}
            row = {"episode": d.name, "frames_to_end": len(ep) - 1 - i, "command": command, "speed_mps": round(speed, 2),
                   "teacher_mps": round(target_speed_mps(teacher.waypoints(obs)), 2)}
            for name, agent in agents.items():
                target, stop_prob = student_view(agent, ep.rgb(i), speed, command)
                cfg = agent.controller.cfg
                row[name] = {"mps": round(target, 2), "stop_prob": round(stop_prob, 3),
                             "brakes": bool(target < cfg.brake_below_mps or stop_prob > cfg.brake_head_threshold)}
            rows.append(row)
    stops = [r for r in rows if r["teacher_mps"] < 1.0]
    goes = [r for r in rows if r["teacher_mps"] >= 1.0]

    def share(group, name, test):
        return round(float(np.mean([test(r[name]) for r in group])), 3) if group else None

    summary = {name: {"brakes_where_teacher_stops": share(stops, name, lambda s: s["brakes"]),
                      "head_says_stop_where_teacher_stops": share(stops, name, lambda s: s["stop_prob"] > 0.5),
                      "brakes_where_teacher_goes": share(goes, name, lambda s: s["brakes"]),
                      "mean_stop_prob_where_teacher_stops": share(stops, name, lambda s: s["stop_prob"])}
               for name in agents}
    print(json.dumps({"frames": len(rows), "teacher_stop_frames": len(stops), "summary": summary, "rows": rows},
                     indent=0))


if __name__ == "__main__":
    main()

"""On the last kept frames before each collision of a DAgger buffer (frames the stage trained on): the target speed
(mean waypoint gap / gap time, what the controller drives to; below 1 m/s it brakes) of the commanded branch, as the
teacher labels it from the BEV and as each student predicts it from the image.
Usage: python fit_on_buffer.py BUFFER_EPISODES_DIR TEACHER_CKPT NAME=STUDENT_CKPT... [--last N]"""
import argparse
import json
from pathlib import Path

import numpy as np

from lbc.agents.control import target_speed_mps
from lbc.agents.learned import CameraAgent, load_learned_agent
from lbc.data.episodes import Episode


def student_target_mps(agent: CameraAgent, rgb: np.ndarray, speed_mps: float, command: int) -> float:
    """The target speed of ``agent``'s commanded branch on one image (single-image nets: no history kept)."""
    agent.reset()
    allb = agent.predict_all(agent.stacked_input(rgb), speed_mps)
    return target_speed_mps(agent.projection.image_norm_to_ego(allb[command - 1]).numpy())


def load_students(specs: list[str]) -> dict[str, CameraAgent]:
    """``NAME=CHECKPOINT`` arguments -> camera agents by name."""
    return {name: load_learned_agent("camera", Path(ckpt)) for name, ckpt in (s.split("=", 1) for s in specs)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("buffer", type=Path)
    ap.add_argument("teacher", type=Path)
    ap.add_argument("students", nargs="+", metavar="NAME=CKPT")
    ap.add_argument("--last", type=int, default=20)
    args = ap.parse_args()
    teacher = load_learned_agent("privileged", args.teacher)
    agents = load_students(args.students)
    rows = []
    for d in sorted(args.buffer.iterdir()):
        meta = json.loads((d / "meta.json").read_text())
        if meta.get("end") != "collision":
            continue
        ep = Episode(d)
        for i in range(max(0, len(ep) - args.last), len(ep)):
            speed, command = float(ep["speed_mps"][i]), int(ep["command"][i])
            obs = {"bev": ep.bev(i), "speed_mps": np.array([speed], np.float32), "command": command}
            row = {"episode": d.name, "frames_to_end": len(ep) - 1 - i, "command": command,
                   "speed_mps": round(speed, 2), "teacher_mps": round(target_speed_mps(teacher.waypoints(obs)), 2)}
            for name, agent in agents.items():
                row[name + "_mps"] = round(student_target_mps(agent, ep.rgb(i), speed, command), 2)
            rows.append(row)
    summary = {}
    for key in ["teacher_mps"] + [n + "_mps" for n in agents]:
        v = np.array([r[key] for r in rows])
        summary[key] = {"mean": round(float(v.mean()), 2), "share_below_1mps": round(float((v < 1.0).mean()), 3)}
    stops = [r for r in rows if r["teacher_mps"] < 1.0]
    agree = {n: round(float(np.mean([r[n + "_mps"] < 1.0 for r in stops])), 3) if stops else None for n in agents}
    print(json.dumps({"frames": len(rows), "teacher_stop_frames": len(stops),
                      "students_stop_where_teacher_stops": agree, "summary": summary, "rows": rows}, indent=0))


if __name__ == "__main__":
    main()

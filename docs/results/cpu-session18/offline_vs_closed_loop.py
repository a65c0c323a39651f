"""Which offline error of a camera student tracks its closed-loop success: the students' blocks of a
``val_breakdown.py`` output paired with their acceptance benchmarks (found by the checkpoint named in each eval
folder's config.json), with the Spearman rank correlation of each offline number against the success count.

    python docs/results/cpu-session18/offline_vs_closed_loop.py BREAKDOWN.txt
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import numpy as np

EVALS = sorted(Path("docs/results").glob("cpu-session1[3-8]/eval_camera_*"))


def successes() -> dict[str, int]:
    """checkpoint -> completed episodes of its acceptance benchmark (the first eval folder naming it)."""
    out: dict[str, int] = {}
    for folder in EVALS:
        if "_still_" in folder.name:  # a probe with a modified agent, not the student as it drives
            continue
        ckpt = json.loads((folder / "config.json").read_text())["checkpoint"]
        rows = [json.loads(line) for line in (folder / "episodes.jsonl").read_text().splitlines() if line]
        out.setdefault(ckpt, sum(r["success"] for r in rows))
    return out


def blocks(text: str) -> dict[str, dict[str, float]]:
    """student -> offline numbers read from its block of the breakdown."""
    out: dict[str, dict[str, float]] = {}
    for block in re.split(r"\n(?=runs/)", text)[1:]:
        name = block.splitlines()[0].strip()
        num = lambda pattern: float(re.search(pattern, block).group(1))  # noqa: E731
        out[name] = {"taken L1": num(r"taken: ([\d.]+)"),
                     "|dy| 5th": float(re.search(r"across \(\|dy\|\):(.*)", block).group(1).split()[-1]),
                     "FOLLOW moving": num(r"FOLLOW +moving.*?taken ([\d.]+)"),
                     "FOLLOW moving, last": num(r"FOLLOW +moving.*?last waypoint ([\d.]+)"),
                     "turns moving": np.mean([num(rf"{c} +moving.*?taken ([\d.]+)") for c in ("LEFT", "RIGHT")]),
                     "stop/go disagreements": sum(int(v) for v in re.findall(r"(?:stops, student goes|goes, student stops) +(\d+)", block))}
    return out


def spearman(a: np.ndarray, b: np.ndarray) -> float:
    ra, rb = np.argsort(np.argsort(a)), np.argsort(np.argsort(b))
    return float(np.corrcoef(ra, rb)[0, 1])


def main(path: str) -> None:
    wins, offline = successes(), blocks(Path(path).read_text())
    names = [n for n in offline if n in wins]
    keys = list(offline[names[0]])
    print(f"{'student':38s} {'success':>7s} " + " ".join(f"{k:>21s}" for k in keys))
    for n in sorted(names, key=lambda n: wins[n]):
        print(f"{n:38s} {wins[n]:7d} " + " ".join(f"{offline[n][k]:21.3f}" for k in keys))
    y = np.array([wins[n] for n in names], float)
    print(f"{'Spearman rank correlation with success':46s} "
          + " ".join(f"{spearman(np.array([offline[n][k] for n in names]), y):21.2f}" for k in keys))


if __name__ == "__main__":
    main(sys.argv[1])

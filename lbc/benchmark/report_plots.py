"""The report's figures: infractions per 10 km (like the paper's Figure 5) and a map per town with
every infraction where it happened. Matplotlib runs headless (Agg); files are written atomically.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from lbc.benchmark.report_data import INFRACTION_KINDS, Infractions  # noqa: E402
from lbc.sim.roadmap import RoadMap  # noqa: E402

KIND_NAMES: dict[str, str] = {"red_lights": "red light", "vehicle": "vehicle collision",
                              "pedestrian": "pedestrian collision", "static": "static collision"}
KIND_COLOURS: dict[str, str] = {"red_lights": "#d62728", "vehicle": "#1f77b4",
                                "pedestrian": "#e377c2", "static": "#ff7f0e"}
LABEL_MARKERS: tuple[str, ...] = ("o", "s", "^", "D", "v", "P", "X", "*", "<", ">")


def save_figure(fig: Figure, path: Path, dpi: int = 110, extra: tuple = ()) -> Path:
    """Save ``fig`` as PNG through a temp file in the same folder and a rename; close it.

    ``extra``: artists outside the axes (legends) that the tight bounding box must include.
    """
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    try:
        fig.savefig(tmp, format="png", dpi=dpi, bbox_inches="tight", bbox_extra_artists=list(extra) or None)
        os.replace(tmp, path)
    finally:
        plt.close(fig)
        tmp.unlink(missing_ok=True)
    return path


# ----------------------------------------------------------------------------- infractions
def _infraction_axes(ax, title: str, by_label: dict[str, Infractions]) -> None:
    """Grouped bars: one group per agent label, one bar per infraction kind."""
    names = list(by_label)
    width = 0.8 / len(INFRACTION_KINDS)
    top = 0.0
    for k, kind in enumerate(INFRACTION_KINDS):
        xs = [i + (k - (len(INFRACTION_KINDS) - 1) / 2) * width for i in range(len(names))]
        values = [by_label[n].per_10km(kind) or 0.0 for n in names]
        bars = ax.bar(xs, values, width, color=KIND_COLOURS[kind], label=KIND_NAMES[kind])
        ax.bar_label(bars, labels=[f"{v:.2f}" if v > 0 else "" for v in values], fontsize=7, padding=1)
        top = max(top, *values)
    ax.set_xticks(range(len(names)))
    ax.set_xticklabels([f"{n}\n({by_label[n].km:.1f} km)" for n in names], fontsize=8)
    ax.set_ylabel("per 10 km")
    ax.set_title(title, fontsize=10)
    ax.set_ylim(0.0, 1.15 * top if top > 0 else 1.0)
    if top == 0:
        ax.text(0.5, 0.5, "no infractions", transform=ax.transAxes, ha="center", va="center", color="#555555")
    ax.grid(axis="y", alpha=0.3)


def plot_infractions(groups: dict[str, dict[str, Infractions]], path: Path) -> Path:
    """One panel per condition title (e.g. "nocrash: town02 / test"), bars per agent label."""
    n = len(groups)
    cols = 1 if n == 1 else 2
    rows = math.ceil(n / cols)
    widest = max(len(g) for g in groups.values())
    fig, axes = plt.subplots(rows, cols, figsize=(cols * max(4.5, 1.3 * widest + 1.5), 3.2 * rows), squeeze=False)
    for ax, (title, by_label) in zip(axes.flat, groups.items()):
        _infraction_axes(ax, title, by_label)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    handles, names = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, names, loc="upper center", ncol=len(names), bbox_to_anchor=(0.5, 1.0), fontsize=9,
               frameon=False)
    fig.suptitle("Infractions per 10 km driven", y=1.06)
    fig.tight_layout()
    return save_figure(fig, path)


# ----------------------------------------------------------------------------- maps
def _draw_roads(ax, roadmap: RoadMap) -> None:
    ax.add_collection(PolyCollection(roadmap.road_quads, facecolors="#c8c8c8", edgecolors="none", zorder=1))
    ax.add_collection(PolyCollection(roadmap.junctions, facecolors="#b4b4b4", edgecolors="none", zorder=1))
    xmin, ymin, xmax, ymax = roadmap.bounds_m
    pad = 0.03 * max(xmax - xmin, ymax - ymin, 1.0)
    ax.set_xlim(xmin - pad, xmax + pad)
    ax.set_ylim(ymin - pad, ymax + pad)
    ax.set_aspect("equal")


def plot_town_map(town: str, roadmap: RoadMap, points: dict[str, list[tuple[float, float, str]]],
                  labels: list[str], path: Path) -> Path:
    """The town's roads with a marker per infraction: colour = kind, shape = agent label."""
    xmin, ymin, xmax, ymax = roadmap.bounds_m
    aspect = (ymax - ymin) / max(xmax - xmin, 1.0)
    fig, ax = plt.subplots(figsize=(7.5, max(3.0, min(10.0, 7.5 * aspect))))
    _draw_roads(ax, roadmap)
    markers = {label: LABEL_MARKERS[i % len(LABEL_MARKERS)] for i, label in enumerate(labels)}
    for kind, pts in points.items():
        for label in labels:
            xy = [(x, y) for x, y, lab in pts if lab == label]
            if xy:
                ax.scatter(*zip(*xy), s=28, marker=markers[label], c=KIND_COLOURS[kind], edgecolors="black",
                           linewidths=0.4, alpha=0.85, zorder=3)
    kinds = [Line2D([], [], ls="", marker="o", color=KIND_COLOURS[k], markeredgecolor="black",
                    label=f"{KIND_NAMES[k]} ({len(points[k])})") for k in INFRACTION_KINDS]
    per_label = {lab: sum(p[2] == lab for pts in points.values() for p in pts) for lab in labels}
    agents = [Line2D([], [], ls="", marker=markers[lab], color="white", markeredgecolor="black",
                     label=f"{lab} ({per_label[lab]})") for lab in labels]
    first = ax.legend(handles=kinds, title="infraction", loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    ax.add_artist(first)
    second = ax.legend(handles=agents, title="agent", loc="lower left", bbox_to_anchor=(1.01, 0.0), fontsize=8)
    ax.set_title(f"{town}: where the infractions happened", fontsize=10)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    return save_figure(fig, path, extra=(first, second))

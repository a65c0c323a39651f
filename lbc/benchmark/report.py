"""``lbc report``: tables, CSV files and figures from benchmark output folders.

:func:`write_report` reads each folder's ``config.json`` and ``episodes.jsonl`` and writes into
the output folder ``report.md`` (CoRL2017 table like the paper's Table 2, NoCrash like Table 3,
infractions per 10 km, outcomes, ablation), ``success.csv``, ``infractions.csv``,
``ablation.csv``, ``infractions.png`` and one ``map_<town>.png`` per town.
"""

from __future__ import annotations

import csv
import io
import os
import re
from pathlib import Path

from lbc.benchmark import report_data as data
from lbc.benchmark.records import CONFIG_FILE, EPISODES_FILE, FAILURE_REASONS, EpisodeRecord
from lbc.benchmark.report_data import Condition, Result, Stat
from lbc.benchmark.suites import SUITES
from lbc.errors import LbcError
from lbc.sim.events import EGO_STANDING_MPS

SUITE_TITLES: dict[str, str] = {"corl2017": "CoRL2017", "nocrash": "NoCrash"}
SUCCESS_COLUMNS = ("suite", "task", "town", "weather_split", "label", "n_seeds", "n_episodes",
                   "success_mean_pct", "success_std_pct")
INFRACTION_COLUMNS = ("suite", "town", "weather_split", "label", "km", "red_lights_per_10km", "vehicle_per_10km",
                      "pedestrian_per_10km", "static_per_10km", "collisions_per_10km", "ego_standing_per_10km",
                      "ego_moving_per_10km")
ABLATION_COLUMNS = ("label", "town", "weather_split", "n_seeds", "n_episodes", "success_mean_pct", "success_std_pct")
PER_10KM_KINDS = ("red_lights", "vehicle", "pedestrian", "static", "collisions", "ego_standing", "ego_moving")
DASH = "–"


# ----------------------------------------------------------------------------- small helpers
def write_text_atomic(path: Path, text: str) -> Path:
    """Write ``text`` through a temp file in the same folder and a rename."""
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)
    return path


def csv_text(columns: tuple[str, ...], rows: list[list]) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(columns)
    writer.writerows(rows)
    return buf.getvalue()


def num(value: float | None, digits: int = 3) -> str:
    """A CSV number; empty when undefined."""
    return "" if value is None else f"{value:.{digits}f}"


def fmt_stat(stat: Stat | None) -> str:
    """``mean ± std`` in percent, the mean alone with one seed, a dash with no episodes."""
    if stat is None:
        return DASH
    return f"{stat.mean_pct:.1f}" if stat.std_pct is None else f"{stat.mean_pct:.1f} ± {stat.std_pct:.1f}"


def cell(text: object) -> str:
    return str(text).replace("|", "\\|")


def md_table(header: list[str], rows: list[list]) -> list[str]:
    lines = ["| " + " | ".join(cell(h) for h in header) + " |", "|" + "---|" * len(header)]
    return lines + ["| " + " | ".join(cell(v) for v in row) + " |" for row in rows]


def controller_note(config: dict) -> str:
    """A result folder's controller in a few words (see :func:`header`)."""
    controller = config.get("controller")
    if not controller:
        return DASH
    creep_s = controller.get("creep_after_s", 0.0)
    note = f"creep after {creep_s:g} s" if creep_s else "paper"
    overrides = config.get("controller_overrides") or {}
    return note + "".join(f", {k}={v}" for k, v in sorted(overrides.items()))


def cond_name(cond: Condition) -> str:
    return f"{cond[0]} / {cond[1]}"


def file_safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name)


# ----------------------------------------------------------------------------- success
def success_rows(records: list[EpisodeRecord], suite: str) -> list[list]:
    """success.csv rows of one suite: one per task x condition x label with episodes."""
    rows = []
    for task in SUITES[suite]:
        for town, split in data.conditions(records):
            for label in data.labels(records):
                stat = data.success_stat(data.select(records, task=task, town=town, weather_split=split, label=label))
                if stat is not None:
                    rows.append([suite, task, town, split, label, stat.n_seeds, stat.n_episodes,
                                 num(stat.mean_pct), num(stat.std_pct)])
    return rows


def success_table(records: list[EpisodeRecord], suite: str) -> list[str]:
    """Rows = task (or NoCrash condition) x agent, columns = town / weather split."""
    conds = data.conditions(records)
    rows = []
    for task in SUITES[suite]:
        for label in data.labels(records):
            stats = [data.success_stat(data.select(records, task=task, town=t, weather_split=s, label=label))
                     for t, s in conds]
            if any(stats):
                rows.append([task, label, *(fmt_stat(st) for st in stats)])
    first = "task" if suite == "corl2017" else "condition"
    return md_table([first, "agent", *(cond_name(c) for c in conds)], rows)


# ----------------------------------------------------------------------------- outcomes
def outcome_table(records: list[EpisodeRecord], suite: str) -> list[str]:
    """Per task x agent over all conditions: episodes, successes, route completion, failure reasons."""
    rows = []
    for task in SUITES[suite]:
        for label in data.labels(records):
            group = data.select(records, task=task, label=label)
            if group:
                o = data.outcomes(group)
                rows.append([task, label, o["episodes"], o["successes"], f"{o['completion_pct']:.1f}",
                             *(o[r] for r in FAILURE_REASONS)])
    return md_table(["task", "agent", "episodes", "successes", "mean route completion %", *FAILURE_REASONS], rows)


# ----------------------------------------------------------------------------- infractions
def infraction_groups(records: list[EpisodeRecord]) -> dict[tuple[str, str, str, str], data.Infractions]:
    """Infractions per (suite, town, weather split, label), over all tasks."""
    out = {}
    for suite in SUITES:
        recs = data.select(records, suite=suite)
        for town, split in data.conditions(recs):
            for label in data.labels(recs):
                group = data.select(recs, town=town, weather_split=split, label=label)
                if group:
                    out[(suite, town, split, label)] = data.infractions(group)
    return out


def infraction_rows(groups: dict[tuple[str, str, str, str], data.Infractions]) -> list[list]:
    return [[*key, num(inf.km), *(num(inf.per_10km(k)) for k in PER_10KM_KINDS)] for key, inf in groups.items()]


def infraction_table(groups: dict[tuple[str, str, str, str], data.Infractions], suite: str) -> list[str]:
    rows = []
    for (s, town, split, label), inf in groups.items():
        if s == suite:
            per = [inf.per_10km(k) for k in PER_10KM_KINDS]
            rows.append([cond_name((town, split)), label, f"{inf.km:.2f}",
                         *(DASH if v is None else f"{v:.2f}" for v in per)])
    return md_table(["town / weather", "agent", "km", "red lights", "vehicle", "pedestrian", "static",
                     "all collisions", "ego standing", "ego moving"], rows)


def chart_groups(groups: dict[tuple[str, str, str, str], data.Infractions]) -> dict[str, dict[str, data.Infractions]]:
    """Panels for the chart: "<suite>: <town> / <split>" -> label -> infractions."""
    panels: dict[str, dict[str, data.Infractions]] = {}
    for (suite, town, split, label), inf in groups.items():
        panels.setdefault(f"{SUITE_TITLES[suite]}: {town} / {split}", {})[label] = inf
    return panels


# ----------------------------------------------------------------------------- ablation
def ablation_stats(records: list[EpisodeRecord]) -> tuple[list[str], list[Condition], dict]:
    """Ablation labels present, test-town/test-weather conditions, and (label, cond) -> Stat."""
    nav = data.select(records, suite=data.ABLATION_TASK[0], task=data.ABLATION_TASK[1])
    names, conds = data.ablation_labels(nav), data.ablation_conditions(nav)
    stats = {(lab, c): data.success_stat(data.select(nav, label=lab, town=c[0], weather_split=c[1]))
             for lab in names for c in conds}
    return names, conds, stats


def ablation_rows(names: list[str], conds: list[Condition], stats: dict) -> list[list]:
    return [[lab, *c, st.n_seeds, st.n_episodes, num(st.mean_pct), num(st.std_pct)]
            for lab in names for c in conds if (st := stats[(lab, c)]) is not None]


def ablation_section(names: list[str], conds: list[Condition], stats: dict) -> list[str]:
    lines = ["## Ablation", ""]
    if not names:
        return lines + [f"_No ablation runs (labels {', '.join(data.ABLATION_LABELS)} on CoRL2017 navigation); "
                        "section skipped._", ""]
    if not conds:
        return lines + ["_The ablation runs have no CoRL2017 navigation episodes in a test town with test weather; "
                        "section skipped._", ""]
    rows = [[lab, *(fmt_stat(stats[(lab, c)]) for c in conds)] for lab in names]
    lines += ["CoRL2017 `navigation` success rate (%) in the test town with test weather, mean ± sample std "
              "over seeds.", ""]
    return lines + md_table(["variant", *(f"navigation, {cond_name(c)}" for c in conds)], rows) + [""]


# ----------------------------------------------------------------------------- maps
def town_net(results: list[Result], town: str) -> tuple[Path | None, str]:
    """The first existing net file of the town among the configs, else None and why not."""
    paths = [Path(r.config["net_path"]) for r in results if r.town == town and r.config.get("net_path")]
    for path in paths:
        if path.is_file():
            return path, ""
    if not paths:
        return None, f"no `net_path` in the {CONFIG_FILE} of its folders"
    return None, f"net file `{paths[0]}` no longer exists"


def plots():
    """The figure module (imports matplotlib); a clear error when matplotlib is not installed."""
    try:
        from lbc.benchmark import report_plots
    except ImportError as exc:
        raise LbcError(f"lbc report needs matplotlib ({exc}); install it: pip install 'matplotlib>=3.8,<4'") from None
    return report_plots


def write_maps(results: list[Result], records: list[EpisodeRecord], out_dir: Path) -> list[str]:
    """One map per town with infraction markers; a note instead where the net cannot be read."""
    from lbc.sim.roadmap import load_roadmap

    lines = ["## Infraction locations", ""]
    for town in data.towns(records):
        net, why = town_net(results, town)
        if net is not None:
            try:
                roadmap = load_roadmap(net)
            except LbcError as exc:
                net, why = None, f"net file `{net}` cannot be read ({exc})"
        if net is None:
            lines += [f"_Map of {town} skipped: {why}._", ""]
            continue
        recs = data.select(records, town=town)
        name = f"map_{file_safe(town)}.png"
        plots().plot_town_map(town, roadmap, data.infraction_points(recs), data.labels(recs), out_dir / name)
        lines += [f"### {town}", "", f"![Infraction locations in {town}]({name})", ""]
    return lines


# ----------------------------------------------------------------------------- report
def header(results: list[Result]) -> list[str]:
    lines = ["# Benchmark report", "",
             f"Made from {len(results)} result folder(s): " + ", ".join(f"`{r.path}`" for r in results) + ". "
             f"Every table, CSV file and figure below is computed from the `{EPISODES_FILE}` files of these "
             f"folders (and their `{CONFIG_FILE}`); the maps also draw each town's net from `net_path`.", ""]
    rows = [[f"`{r.path}`", r.suite, r.town, r.label, r.config.get("agent", DASH), r.config.get("profile", DASH),
             ", ".join(r.config.get("weathers", [])) or DASH, r.config.get("seeds", DASH), len(r.records),
             controller_note(r.config)]
            for r in results]
    lines += md_table(["folder", "suite", "town", "label", "agent", "profile", "weathers", "seeds", "episodes",
                       "controller"], rows)
    lines += ["", "_controller_: the waypoint controller a learned agent drove with, as its folder records it: "
              "`paper` = the paper's PID controllers, `creep after S s` = ours with the creep (a car standing for S "
              "seconds sets off slowly for a moment; `lbc/agents/control.py`), then any `--set controller.KEY=VALUE` "
              f"overrides; {DASH} = none (the autopilot drives without one)."]
    dups = sum(r.duplicates for r in results)
    if dups:
        lines += ["", f"_{dups} repeated episode line(s) were ignored (the last line of each episode counts)._"]
    return lines + [""]


def suite_section(records: list[EpisodeRecord], suite: str, groups: dict) -> list[str]:
    title = SUITE_TITLES[suite]
    paper = "Table 2" if suite == "corl2017" else "Table 3"
    return [f"## {title}", "", f"### Success rate (%) — laid out like the paper's {paper}", "",
            "Per seed, the success rate over that seed's episodes in the cell; shown as mean ± sample std "
            "(ddof=1) over seeds, the mean alone with one seed.", "",
            *success_table(records, suite), "",
            "### Infractions per 10 km", "", "Counts over all tasks of the condition, divided by the distance driven. "
            "_ego standing_: collisions (of any kind) where the ego stood (below "
            f"{EGO_STANDING_MPS} m/s) and another road user moved into it, the world's share; _ego moving_: the rest.",
            "", *infraction_table(groups, suite), "",
            "### Route completion and failure reasons", "", "Over all towns and weathers of the suite.", "",
            *outcome_table(records, suite), ""]


def write_report(result_dirs: list[Path], out_dir: Path) -> Path:
    """Write report.md, success/infractions/ablation CSVs and PNG figures into ``out_dir``; return report.md."""
    results = data.load_results(result_dirs)
    figures = plots()
    records = data.all_records(results)
    out_dir = Path(out_dir)
    if out_dir.exists() and not out_dir.is_dir():
        raise LbcError(f"report output {str(out_dir)!r} is a file, not a folder; give a folder with --out")
    out_dir.mkdir(parents=True, exist_ok=True)
    groups = infraction_groups(records)
    lines = header(results)
    for suite in data.suites(results):
        lines += suite_section(data.select(records, suite=suite), suite, groups)
    figures.plot_infractions(chart_groups(groups), out_dir / "infractions.png")
    lines += ["## Infractions chart (like the paper's Figure 5)", "", "![Infractions per 10 km](infractions.png)", ""]
    lines += write_maps(results, records, out_dir)
    ablation = ablation_stats(records)
    lines += ablation_section(*ablation)
    success = [row for suite in data.suites(results) for row in success_rows(data.select(records, suite=suite), suite)]
    write_text_atomic(out_dir / "success.csv", csv_text(SUCCESS_COLUMNS, success))
    write_text_atomic(out_dir / "infractions.csv", csv_text(INFRACTION_COLUMNS, infraction_rows(groups)))
    write_text_atomic(out_dir / "ablation.csv", csv_text(ABLATION_COLUMNS, ablation_rows(*ablation)))
    return write_text_atomic(out_dir / "report.md", "\n".join(lines))

"""The ``lbc`` command: one entry point with subcommands."""

from __future__ import annotations

import argparse
import dataclasses
import json
import signal
import sys
import warnings
from pathlib import Path
from typing import Callable

from lbc.errors import LbcError


class _DefaultsHelp(argparse.ArgumentDefaultsHelpFormatter):
    """Adds "(default: ...)" to a flag's help unless the help already says its default or it has none."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        if "(default" in text or action.default is None or action.default is argparse.SUPPRESS:
            return text
        return super()._get_help_string(action)


def _add_world_args(p: argparse.ArgumentParser) -> None:
    from lbc.sim.traffic import TRAFFIC_LEVELS

    p.add_argument("--town", default="town01",
                   help="built-in town (town01, town02) or a path to any SUMO .net.xml (default: town01)")
    p.add_argument("--keep-net", action="store_true",
                   help="use the net as it is (do not add signals to a net that has none)")
    p.add_argument("--weather", default="ClearNoon", help="weather name, e.g. ClearNoon, WetSunset (default: ClearNoon)")
    p.add_argument("--traffic", default="regular", help=f"traffic level: {', '.join(TRAFFIC_LEVELS)} (default: regular)")
    p.add_argument("--vehicles", type=int, default=None, help="number of NPC vehicles (overrides --traffic)")
    p.add_argument("--pedestrians", type=int, default=None, help="number of pedestrians (overrides --traffic)")
    p.add_argument("--jaywalk-share", type=float, default=0.1,
                   help="share of pedestrians that cross against the signal (default: 0.1)")


def _add_controller_arg(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--controller", action="append", default=None, metavar="KEY=VALUE",
                        help="learned agents: replace one field of the waypoint controller, e.g. brake_below_mps=0.5, "
                             "or one per-command entry, the command by number (1 LEFT, 2 RIGHT, 3 STRAIGHT, "
                             "4 FOLLOW): waypoint_index.2=2, lateral.2.kp=1.0, speed.ki=0.1 (repeatable; a wrong "
                             "key lists the valid ones; recorded in the benchmark's config.json)")


def _world_config(args: argparse.Namespace):
    from lbc.sim.traffic import TrafficConfig
    from lbc.sim.world import WorldConfig

    traffic = TrafficConfig(args.traffic, args.vehicles, args.pedestrians, args.jaywalk_share)
    return WorldConfig(town=args.town, weather=args.weather, traffic=traffic, add_signals=not args.keep_net)


def cmd_drive(args: argparse.Namespace) -> int:
    from lbc.agents.control import parse_controller_overrides
    from lbc.agents.registry import make_agent
    from lbc.drive import drive
    from lbc.fileio import write_json_atomic
    from lbc.env.urban import EnvConfig

    agent = make_agent(args.agent, args.checkpoint, parse_controller_overrides(args.controller or ()))
    if args.steps is not None and args.steps <= 0:
        raise LbcError(f"--steps must be positive, got {args.steps}")
    route = [args.start_edge, args.goal_edge] if args.start_edge or args.goal_edge else None
    if route is not None and not (args.start_edge and args.goal_edge):
        raise LbcError("give both --start-edge and --goal-edge, or neither (a random route)")
    metrics = drive(agent, EnvConfig(world=_world_config(args)), args.seed, args.steps, args.video, route,
                    progress=not args.quiet)
    if args.metrics:
        write_json_atomic(args.metrics, metrics)
    summary = {k: metrics[k] for k in ("steps", "distance_m", "arrived", "route_completion", "wall_s", "steps_per_s")}
    summary.update(collisions=len(metrics["collisions"]), red_lights=len(metrics["red_lights"]))
    print(json.dumps(summary))
    return 0


def cmd_bench(args: argparse.Namespace) -> int:
    if args.bench == "train":
        from lbc.bench.train_speed import run_train_benchmark
        from lbc.profiles import get_profile

        profile = get_profile(args.profile)
        if args.precision != "profile":  # every stage at the precision asked, to compare them in one run
            profile = dataclasses.replace(
                profile, privileged=dataclasses.replace(profile.privileged, precision=args.precision),
                distill=dataclasses.replace(profile.distill, precision=args.precision))
        records = run_train_benchmark(profile, args.data, args.batches, args.workers)
        print(json.dumps(records, indent=None if args.json else 2))
        return 0
    from lbc.bench.world_speed import run_world_benchmark
    from lbc.sensors.camera import CameraConfig

    try:
        width, height = (int(v) for v in args.camera.lower().split("x"))
    except ValueError:
        raise LbcError(f"--camera must look like 384x160, got {args.camera!r}") from None
    records = run_world_benchmark(town=args.town, steps=args.steps, seed=args.seed,
                                  traffic_levels=tuple(args.traffic), sensor_sets=tuple(args.sensors),
                                  camera=CameraConfig(width_px=width, height_px=height), progress=not args.json)
    print(json.dumps(records, indent=None if args.json else 2))
    return 0


def cmd_collect(args: argparse.Namespace) -> int:
    from lbc.data.collect import collect
    from lbc.profiles import get_profile

    stats = collect(args.out, get_profile(args.profile), town=args.town, weathers=args.weathers, traffic=args.traffic,
                    episodes=args.episodes, workers=args.workers, seed=args.seed, progress=not args.quiet)
    print(json.dumps(stats))
    return 0


def cmd_train(args: argparse.Namespace) -> int:
    from lbc.profiles import get_profile

    profile = get_profile(args.profile)
    if args.workers < 0:
        raise LbcError(f"--workers must be >= 0, got {args.workers}")
    common = dict(seed=args.seed, workers=args.workers, progress=not args.quiet)
    if args.stage in ("distill", "dagger") and args.teacher is None:
        raise LbcError(f"`lbc train {args.stage}` needs --teacher (the privileged model.pt)")
    if args.stage == "privileged":
        from lbc.train.privileged import train_privileged

        result = train_privileged(profile, args.data, args.out, **common)
    elif args.stage == "recover":
        from lbc.train.recover import train_recover

        if args.init is None:
            raise LbcError("`lbc train recover` needs --init (the privileged model.pt of `lbc train privileged`)")
        if args.rollout_workers < 1:
            raise LbcError(f"--rollout-workers must be >= 1, got {args.rollout_workers}")
        result = train_recover(profile, args.data, args.out, init=args.init, town=args.town,
                               rollout_workers=args.rollout_workers, **common)
    elif args.stage in ("distill", "direct"):
        from lbc.train.distill import train_camera

        teacher = args.teacher if args.stage == "distill" else None
        result = train_camera(profile, args.data, args.out, teacher_path=teacher, branches=args.branches,
                              init=args.init, **common)
    else:
        from lbc.train.dagger import train_dagger

        if args.init is None:
            raise LbcError("`lbc train dagger` needs --init (the distilled camera model.pt)")
        result = train_dagger(profile, args.data, args.out, teacher_path=args.teacher, init=args.init,
                              town=args.town, **common)
    from lbc.train.common import write_stage_result

    print(json.dumps(write_stage_result(args.out, result)))
    return 0


def cmd_benchmark(args: argparse.Namespace) -> int:
    from lbc.agents.control import parse_controller_overrides
    from lbc.bench.runner import BenchmarkConfig, run_benchmark

    if args.episodes is not None and args.episodes <= 0:
        raise LbcError(f"--episodes must be positive, got {args.episodes}")
    cfg = BenchmarkConfig(suite=args.suite, town=args.town, agent=args.agent,
                          checkpoint=str(args.checkpoint) if args.checkpoint else None, label=args.label,
                          tasks=args.tasks, weathers=args.weathers, seeds=args.seeds, add_signals=not args.keep_net,
                          routes=args.routes, weather_mode=args.weather_mode,
                          controller_overrides=parse_controller_overrides(args.controller or ()))
    print(json.dumps(run_benchmark(cfg, args.out, workers=args.workers, episodes=args.episodes,
                                   progress=not args.quiet)))
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    from lbc.bench.report import write_report

    print(write_report(list(args.dirs), args.out))
    return 0


def cmd_reproduce(args: argparse.Namespace) -> int:
    from lbc.reproduce import reproduce

    print(json.dumps(reproduce(args.profile, args.out, quick=args.quick, workers=args.workers,
                               progress=not args.quiet)))
    return 0


def build_parser() -> argparse.ArgumentParser:
    from lbc.agents.registry import AGENT_NAMES

    parser = argparse.ArgumentParser(prog="lbc", description="Learning by Cheating on an embedded SUMO world")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("drive", help="drive one episode with an agent; optional video and metrics",
                       formatter_class=_DefaultsHelp)
    p.add_argument("--agent", default="autopilot", help=f"agent: {', '.join(AGENT_NAMES)}")
    p.add_argument("--checkpoint", type=Path, default=None, help="checkpoint of a learned agent")
    _add_controller_arg(p)
    _add_world_args(p)
    p.add_argument("--seed", type=int, default=0, help="seed of route, traffic and SUMO")
    p.add_argument("--steps", type=int, default=None,
                   help="stop after this many 0.1 s steps (default: the route's time limit)")
    p.add_argument("--start-edge", default=None, help="route start edge id (default: random route)")
    p.add_argument("--goal-edge", default=None, help="route goal edge id")
    p.add_argument("--video", type=Path, default=None, help="write camera | BEV video here (.mp4)")
    p.add_argument("--metrics", type=Path, default=None, help="write the metrics JSON here")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_drive)

    c = sub.add_parser("collect", help="record expert (autopilot) episodes for training; resumable",
                       formatter_class=_DefaultsHelp)
    c.add_argument("--profile", default="cpu", help="run profile: paper, cpu, smoke (sets camera size and defaults)")
    c.add_argument("--town", default=None, help="town (default: the profile's, town01)")
    c.add_argument("--weathers", default=None, help="weather split (train, all) or comma list (default: train)")
    c.add_argument("--traffic", default=None, help="traffic level (default: the profile's, dense)")
    c.add_argument("--episodes", type=int, default=None, help="episodes to keep (default: the profile's)")
    c.add_argument("--workers", type=int, default=1, help="parallel worker processes (one SUMO each)")
    c.add_argument("--seed", type=int, default=0, help="base seed (episode i uses a seed derived from it and i)")
    c.add_argument("--out", type=Path, required=True, help="dataset folder (rerun the same command to resume)")
    c.add_argument("--quiet", action="store_true", help="no progress bar")
    c.set_defaults(func=cmd_collect)

    t = sub.add_parser("train", help="train a stage: privileged, recover, distill, dagger, direct; resumable",
                       formatter_class=_DefaultsHelp)
    t.add_argument("stage", choices=["privileged", "recover", "distill", "dagger", "direct"],
                   help="privileged: BEV behaviour cloning; recover: on-policy recovery iterations for the "
                        "privileged agent (the autopilot takes over from where it drove; our addition); distill: "
                        "camera net imitates the privileged net (off-policy, white-box); dagger: on-policy "
                        "iterations; direct: the camera baseline imitating the expert directly")
    t.add_argument("--profile", default="cpu", help="run profile: paper, cpu, smoke")
    t.add_argument("--data", type=Path, required=True, help="expert dataset folder written by `lbc collect`")
    t.add_argument("--out", type=Path, required=True,
                   help="output folder: model.pt, config.json, last.pt, tb/, result.json")
    t.add_argument("--teacher", type=Path, default=None, help="privileged model.pt (distill, dagger)")
    t.add_argument("--init", type=Path, default=None,
                   help="model.pt to start from (dagger: the distilled camera model; recover: the privileged one)")
    t.add_argument("--branches", default="all", help="distill: supervise all command branches or only the taken one")
    t.add_argument("--town", default="town01", help="dagger, recover: town the agent drives in")
    t.add_argument("--seed", type=int, default=0, help="seed of the data order, augmentation and rollouts")
    t.add_argument("--workers", type=int, default=1, help="data-loader worker processes (0 = in the main process)")
    t.add_argument("--rollout-workers", type=int, default=1,
                   help="recover: driving processes (one SUMO each) for the on-policy episodes")
    t.add_argument("--quiet", action="store_true", help="no progress bars")
    t.set_defaults(func=cmd_train)

    k = sub.add_parser("benchmark", help="run an agent on CoRL2017 or NoCrash; one JSON line per episode; resumable",
                       formatter_class=_DefaultsHelp)
    k.add_argument("--agent", default="autopilot", help=f"agent: {', '.join(AGENT_NAMES)}")
    k.add_argument("--checkpoint", type=Path, default=None, help="model.pt of a learned agent")
    _add_controller_arg(k)
    k.add_argument("--label", default=None, help="name in the report (default: LBC, PV, AT or direct by agent)")
    k.add_argument("--suite", default="nocrash", help="corl2017 or nocrash")
    k.add_argument("--tasks", default=None, help="comma list of the suite's tasks (default: all)")
    k.add_argument("--town", default="town02", help="built-in town or a SUMO .net.xml")
    k.add_argument("--keep-net", action="store_true", help="do not add signals to a net that has none")
    k.add_argument("--weathers", default="test", help="train, test, all, or a comma list of weather names")
    k.add_argument("--seeds", type=int, default=3, help="seeds per route and weather")
    k.add_argument("--routes", type=int, default=None, help="only the first N of the 25 routes of each task")
    k.add_argument("--weather-mode", default="all",
                   help="all: every weather x seed x route; cycle: each (route, seed) drives one weather of the split")
    k.add_argument("--workers", type=int, default=1, help="parallel worker processes (one SUMO each)")
    k.add_argument("--episodes", type=int, default=None, help="run only the first N episodes of the selection")
    k.add_argument("--out", type=Path, required=True, help="results folder (rerun to resume)")
    k.add_argument("--quiet", action="store_true", help="no progress bar")
    k.set_defaults(func=cmd_benchmark)

    q = sub.add_parser("reproduce", help="the whole chain: data, all trainings, every benchmark, the report",
                       formatter_class=_DefaultsHelp)
    q.add_argument("--profile", default="cpu", help="paper (GPU), cpu (2 cores, measured: 2 h 14 min with --quick, "
                   "4 h 19 min without) or smoke (a minute)")
    q.add_argument("--out", type=Path, required=True, help="output folder (rerun the same command to resume)")
    q.add_argument("--quick", action="store_true", help="one seed, test town + test weather only")
    q.add_argument("--workers", type=int, default=2, help="parallel SUMO processes for collection and benchmarks")
    q.add_argument("--quiet", action="store_true", help="no progress output")
    q.set_defaults(func=cmd_reproduce)

    r = sub.add_parser("report", help="tables, charts and maps from benchmark folders")
    r.add_argument("dirs", nargs="+", type=Path, help="benchmark output folders")
    r.add_argument("--out", type=Path, default=Path("report"), help="folder for report.md, CSVs and PNGs")
    r.set_defaults(func=cmd_report)

    b = sub.add_parser("bench", help="speed benchmarks (JSON)")
    bsub = b.add_subparsers(dest="bench", required=True)
    w = bsub.add_parser("world", help="steps/s for traffic x sensors, beside the raw libsumo step",
                        formatter_class=_DefaultsHelp)
    w.add_argument("--town", default="town01", help="town name or .net.xml path")
    w.add_argument("--steps", type=int, default=300, help="timed steps per configuration")
    w.add_argument("--seed", type=int, default=0, help="seed of routes and traffic")
    w.add_argument("--traffic", nargs="+", default=["empty", "regular", "dense"], help="traffic levels")
    w.add_argument("--sensors", nargs="+", default=["none", "bev", "camera", "both"], help="sensor sets")
    w.add_argument("--camera", default="384x160", help="camera resolution WIDTHxHEIGHT")
    w.add_argument("--json", action="store_true", help="print only the JSON list (one line)")
    w.set_defaults(func=cmd_bench)
    tr = bsub.add_parser("train", help="training samples/s per stage and loader frames/s (JSON)",
                         formatter_class=_DefaultsHelp)
    tr.add_argument("--profile", default="cpu", help="run profile whose nets and inputs are timed")
    tr.add_argument("--data", type=Path, required=True, help="a dataset collected with that profile")
    tr.add_argument("--batches", type=int, default=20, help="timed batches per stage")
    tr.add_argument("--workers", type=int, default=1, help="data-loader worker processes")
    tr.add_argument("--precision", choices=("profile", "fp32", "bf16"), default="profile",
                    help="the training steps' precision: the profile's per stage, or this one for every stage")
    tr.add_argument("--json", action="store_true", help="print the JSON list on one line")
    tr.set_defaults(func=cmd_bench)
    return parser


def _interrupt(signum, frame) -> None:
    raise KeyboardInterrupt


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    warnings.formatwarning = lambda msg, cat, *a, **k: f"lbc: warning: {msg}\n"
    signal.signal(signal.SIGTERM, _interrupt)  # `kill` stops a job as Ctrl-C does: workers stopped, output kept
    return run_command(args.func, args)


def run_command(func: Callable[[argparse.Namespace], int], args: argparse.Namespace) -> int:
    """Run one subcommand; its expected failures become one line on stderr and an exit status."""
    try:
        return func(args)
    except LbcError as exc:
        print(f"lbc: error: {_own_message(exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("lbc: interrupted", file=sys.stderr)
        return 130
    except RuntimeError as exc:  # torch's SIGCHLD handler: a data-loader worker ended before the main process
        if "DataLoader worker (pid" not in str(exc):  # an exception raised inside a worker, or another error
            raise
        return _worker_ended(exc)


def _own_message(exc: LbcError) -> str:
    """The error's message; one raised inside a data-loader worker (e.g. a damaged frame) comes back from torch as
    "Caught LbcError in DataLoader worker ..." plus the worker's traceback, whose last line holds the message."""
    text = str(exc)
    if not text.startswith("Caught LbcError in DataLoader worker"):
        return text
    last = text.strip().splitlines()[-1]
    return last.split("LbcError: ", 1)[-1]


def _worker_ended(exc: BaseException) -> int:
    """A stopped job whose data-loader worker got the signal first (``kill`` of its process group, ``pkill -f``)
    stops as an interrupted one; any other worker death (e.g. the kernel's out-of-memory kill) is one error line.
    torch may wrap the signal's report ("is killed by signal: ...") in "exited unexpectedly": the chain is read."""
    chain = []
    while exc is not None and len(chain) < 10:
        chain.append(str(exc).strip())
        exc = exc.__cause__ or exc.__context__
    if any("signal: Terminated" in m or "signal: Interrupt" in m for m in chain):
        print("lbc: interrupted", file=sys.stderr)
        return 130
    reports = [m for m in chain if "DataLoader worker" in m]
    report = next((m for m in reports if "signal" in m), reports[0])
    print(f"lbc: error: a data-loader worker ended ({report.rstrip('.')}); the "
          "last checkpoint is kept: rerun the same command to resume (with --workers 0 if memory ran out)",
          file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())

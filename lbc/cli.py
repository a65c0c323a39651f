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

from lbc.errors import LbcError, choose


class _DefaultsHelp(argparse.ArgumentDefaultsHelpFormatter):
    """Adds "(default: ...)" to a flag's help unless the help already says its default or it has none."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        if "(default" in text or action.default in (None, False) or action.default is argparse.SUPPRESS:
            return text
        return super()._get_help_string(action)


def _add_world_args(p: argparse.ArgumentParser) -> None:
    from lbc.sensors.weather import WEATHERS
    from lbc.sim.traffic import TRAFFIC_LEVELS

    p.add_argument("--town", default="town01",
                   help="built-in town (town01, town02), a generated one (gen:SEED[:SIZE[:STYLE]]) or a path to any "
                        "SUMO .net.xml (default: town01)")
    p.add_argument("--keep-net", action="store_true",
                   help="use the net as it is (add no signals to a net that has none, rewrite no signal program "
                        "that never gives some movement a green)")
    p.add_argument("--weather", default="ClearNoon", help=f"weather: {', '.join(WEATHERS)} (default: ClearNoon)")
    p.add_argument("--traffic", default="regular", help=f"traffic level: {', '.join(TRAFFIC_LEVELS)} (default: regular)")
    p.add_argument("--vehicles", type=int, default=None, help="number of NPC vehicles (overrides --traffic)")
    p.add_argument("--pedestrians", type=int, default=None, help="number of pedestrians (overrides --traffic)")
    p.add_argument("--jaywalk-share", type=float, default=0.1,
                   help="share of pedestrians that cross against the signal (default: 0.1)")


def _add_executor_args(p: argparse.ArgumentParser) -> None:
    from lbc.executor import EXECUTORS

    p.add_argument("--executor", default="local", choices=EXECUTORS,
                   help="where the episodes run: this machine's processes, or a Ray cluster (pip install -e "
                        "'.[ray]')")
    p.add_argument("--ray-address", default=None,
                   help="the Ray cluster to join, e.g. HEAD_IP:6379 (default: RAY_ADDRESS, else a new local one)")
    p.add_argument("--cpus-per-worker", type=float, default=1.0, help="CPUs Ray reserves for each worker")


def _executor(args: argparse.Namespace):
    from lbc.executor import Executor

    executor = Executor(args.executor, args.ray_address, args.cpus_per_worker)
    if executor.is_ray:
        from lbc.executor import import_ray

        import_ray()  # one clear line before anything starts when Ray is not installed
    return executor


def _add_set_arg(parser: argparse.ArgumentParser, what: str) -> None:
    examples = {"profile": "distill.lr=5e-4, collect.episodes=40, dagger.iterations=2",
                "controller": "controller.brake_below_mps=0.5, controller.lateral.2.kp=1.4 (commands 1 LEFT, 2 RIGHT, "
                              "3 STRAIGHT, 4 FOLLOW), controller.speed.ki=0.1"}[what]
    parser.add_argument("--set", action="append", default=None, metavar="KEY=VALUE",
                        help=f"replace one field of the {what} (repeatable; a wrong key lists the valid ones; recorded "
                             f"in the run's config), e.g. {examples}")


def _profile(args: argparse.Namespace):
    """The ``--profile`` with its ``--set`` overrides."""
    from lbc.overrides import apply_overrides, parse_set_items
    from lbc.profiles import get_profile

    return apply_overrides(get_profile(args.profile), parse_set_items(args.set or ()))


def _controller_overrides(args: argparse.Namespace) -> dict[str, str]:
    """The ``--set controller.KEY=VALUE`` items as ``{KEY: VALUE}``."""
    from lbc.overrides import parse_set_items

    items = parse_set_items(args.set or ())
    wrong = [k for k in items if not k.startswith("controller.")]
    if wrong:
        raise LbcError(f"--set {wrong[0]}: `lbc {args.command}` takes controller.KEY=VALUE keys only (the learned "
                       "agent's profile comes from its checkpoint), e.g. controller.brake_below_mps=0.5")
    return {k.removeprefix("controller."): v for k, v in items.items()}


def _world_config(args: argparse.Namespace):
    from lbc.sim.traffic import TrafficConfig
    from lbc.sim.world import WorldConfig

    traffic = TrafficConfig(args.traffic, args.vehicles, args.pedestrians, args.jaywalk_share)
    return WorldConfig(town=args.town, weather=args.weather, traffic=traffic, add_signals=not args.keep_net)


def cmd_drive(args: argparse.Namespace) -> int:
    from lbc.agents.registry import make_agent
    from lbc.drive import drive
    from lbc.env.urban import EnvConfig
    from lbc.fileio import write_json_atomic

    agent = make_agent(args.agent, args.checkpoint, _controller_overrides(args))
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


def _camera_size(text: str | None):
    """The CameraConfig of a ``--camera WIDTHxHEIGHT`` (None for None)."""
    from lbc.sensors.camera import CameraConfig

    if text is None:
        return None
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise LbcError(f"--camera must look like 384x160, got {text!r}") from None
    return CameraConfig(width_px=width, height_px=height)


def cmd_speed(args: argparse.Namespace) -> int:
    if args.speed == "train":
        from lbc.profiles import get_profile
        from lbc.speed.train import run_train_benchmark

        profile = get_profile(args.profile)
        if args.precision != "profile":  # every stage at the precision asked, to compare them in one run
            profile = dataclasses.replace(
                profile, privileged=dataclasses.replace(profile.privileged, precision=args.precision),
                distill=dataclasses.replace(profile.distill, precision=args.precision))
        records = run_train_benchmark(profile, args.data, args.batches, args.workers)
    elif args.speed == "loop":
        from lbc.speed.loop import run_loop_benchmark

        records = run_loop_benchmark(args.agent, args.checkpoint, suite=args.suite, town=args.town, tasks=args.tasks,
                                     routes=args.routes, workers=tuple(args.workers), progress=not args.json)
    elif args.speed == "infer":
        from lbc.speed.inference import run_inference_benchmark

        records = run_inference_benchmark(tuple(args.profiles), tuple(args.nets), tuple(args.batch), args.rounds,
                                          args.seconds, args.threads, progress=not args.json)
    elif args.speed == "render":
        from lbc.speed.render import run_render_benchmark

        records = run_render_benchmark(args.sensor, town=args.town, vehicles=args.vehicles,
                                       pedestrians=args.pedestrians, frames=args.frames, seed=args.seed,
                                       threads=args.threads, weathers=args.weathers, camera=_camera_size(args.camera))
    else:
        from lbc.speed.world import run_world_benchmark

        records = run_world_benchmark(town=args.town, steps=args.steps, seed=args.seed,
                                      traffic_levels=tuple(args.traffic), sensor_sets=tuple(args.sensors),
                                      camera=_camera_size(args.camera), progress=not args.json)
    print(json.dumps(records, indent=None if args.json else 2))
    return 0


def cmd_collect(args: argparse.Namespace) -> int:
    from lbc.data.collect import collect

    stats = collect(args.out, _profile(args), town=args.town, weathers=args.weathers, traffic=args.traffic,
                    episodes=args.episodes, workers=args.workers, seed=args.seed, progress=not args.quiet,
                    executor=_executor(args))
    print(json.dumps(stats))
    return 0


def cmd_train(args: argparse.Namespace) -> int:
    from lbc.train.distributed import is_main, launch

    _profile(args)  # one clear line before any rank starts
    if args.workers < 0:
        raise LbcError(f"--workers must be >= 0, got {args.workers}")
    result = launch(args.nproc, _train_stage, args)
    if is_main():
        from lbc.train.common import write_stage_result

        print(json.dumps(write_stage_result(args.out, result)))
    return 0


def _train_stage(args: argparse.Namespace) -> dict:
    """The stage of ``lbc train`` on this rank (rank 0 alone shows progress)."""
    from lbc.train.distributed import is_main

    profile = _profile(args)
    common = dict(seed=args.seed, workers=args.workers, progress=not args.quiet and is_main())
    if args.stage == "privileged":
        from lbc.train.privileged import train_privileged

        return train_privileged(profile, args.data, args.out, **common)
    if args.stage == "recover":
        from lbc.train.recover import train_recover

        if args.rollout_workers < 1:
            raise LbcError(f"--rollout-workers must be >= 1, got {args.rollout_workers}")
        return train_recover(profile, args.data, args.out, init=args.init, town=args.town or profile.collect.town,
                             rollout_workers=args.rollout_workers, **common)
    if args.stage in ("distill", "direct"):
        from lbc.train.distill import train_camera

        if args.stage == "distill":
            return train_camera(profile, args.data, args.out, teacher_path=args.teacher, branches=args.branches,
                                init=args.init, **common)
        return train_camera(profile, args.data, args.out, teacher_path=None, init=args.init, **common)
    from lbc.train.dagger import train_dagger

    return train_dagger(profile, args.data, args.out, teacher_path=args.teacher, init=args.init,
                        town=args.town or profile.collect.town,
                        branches=args.branches, executor=_executor(args), rollout_workers=args.rollout_workers,
                        **common)


def cmd_benchmark(args: argparse.Namespace) -> int:
    from lbc.benchmark.runner import BenchmarkConfig, run_benchmark

    if args.episodes is not None and args.episodes <= 0:
        raise LbcError(f"--episodes must be positive, got {args.episodes}")
    cfg = BenchmarkConfig(suite=args.suite, town=args.town, agent=args.agent,
                          checkpoint=str(args.checkpoint) if args.checkpoint else None, label=args.label,
                          tasks=args.tasks, weathers=args.weathers, seeds=args.seeds, add_signals=not args.keep_net,
                          routes=args.routes, weather_mode=args.weather_mode,
                          controller_overrides=_controller_overrides(args))
    print(json.dumps(run_benchmark(cfg, args.out, workers=args.workers, episodes=args.episodes,
                                   progress=not args.quiet, executor=_executor(args))))
    return 0


def cmd_town(args: argparse.Namespace) -> int:
    import shutil

    from lbc.fileio import atomic_path
    from lbc.sim.town_gen import SIZES, STYLES, TownSpec, describe_net
    from lbc.sim.towns import build_generated_town

    if args.seed < 0:
        raise LbcError(f"--seed must be >= 0, got {args.seed}")
    spec = TownSpec(args.seed, choose("town size", args.size, tuple(SIZES)), choose("town style", args.style, STYLES))
    if not args.out.name.endswith(".net.xml"):
        raise LbcError(f"--out must name a .net.xml file, got {str(args.out)!r}")
    net = build_generated_town(spec)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(args.out) as tmp:
        shutil.copyfile(net, tmp)
    print(json.dumps({"town": spec.name, "out": str(args.out), **describe_net(net)}))
    return 0


def cmd_report(args: argparse.Namespace) -> int:
    from lbc.benchmark.report import write_report

    print(write_report(list(args.dirs), args.out))
    return 0


def cmd_reproduce(args: argparse.Namespace) -> int:
    from lbc.overrides import parse_set_items
    from lbc.reproduce import reproduce

    print(json.dumps(reproduce(args.profile, args.out, quick=args.quick, workers=args.workers,
                               overrides=parse_set_items(args.set or ()), progress=not args.quiet,
                               executor=_executor(args))))
    return 0


def _command(sub, name: str, summary: str, formatter=_DefaultsHelp) -> argparse.ArgumentParser:
    """A subcommand whose one-line summary is both its line in ``lbc --help`` and its own description."""
    return sub.add_parser(name, help=summary, description=summary, formatter_class=formatter)


TRAIN_STAGES: dict[str, str] = {
    "privileged": "the privileged agent (the teacher): behaviour cloning of the expert on the ground-truth BEV",
    "recover": "on-policy recovery iterations for the teacher: the autopilot takes over from where it drove "
               "(our addition; the paper profile's stage between privileged and distill)",
    "distill": "the camera agent (the student) imitates the teacher off-policy on the expert's frames, supervised on "
               "all command branches (white-box) or on the commanded one only",
    "dagger": "on-policy iterations: the student drives, the teacher labels its frames",
    "direct": "the baseline: a camera net imitating the expert's waypoints directly, without a teacher",
}


def _add_train_stage(tsub, stage: str) -> None:
    s = _command(tsub, stage, TRAIN_STAGES[stage])
    s.add_argument("--profile", default="cpu", help="run profile: paper, cpu, smoke")
    _add_set_arg(s, "profile")
    s.add_argument("--data", type=Path, required=True, help="expert dataset folder written by `lbc collect`")
    s.add_argument("--out", type=Path, required=True,
                   help="output folder: model.pt, config.json, last.pt, tb/, result.json (rerun to resume)")
    if stage in ("distill", "dagger"):
        s.add_argument("--teacher", type=Path, required=True, help="the privileged agent's model.pt")
    if stage in ("recover", "dagger"):
        s.add_argument("--init", type=Path, required=True,
                       help="model.pt to start from: " + ("the privileged one" if stage == "recover" else
                                                          "the distilled camera model"))
    elif stage in ("distill", "direct"):
        s.add_argument("--init", type=Path, default=None, help="a camera model.pt to start from (default: random)")
    if stage in ("distill", "dagger"):
        s.add_argument("--branches", default="all", choices=("all", "taken"),
                       help="supervise all command branches (white-box) or only the commanded one")
    if stage in ("recover", "dagger"):
        s.add_argument("--town", default=None, help="town the agent drives in, or a comma list its episodes take in "
                                                    "turn (default: the profile's collection towns)")
    if stage in ("recover", "dagger"):
        s.add_argument("--rollout-workers", type=int, default=1,
                       help="driving processes (one SUMO each) for the on-policy episodes" +
                            (" (or Ray workers); the same buffer for any number" if stage == "dagger" else ""))
    if stage == "dagger":
        _add_executor_args(s)
    s.add_argument("--seed", type=int, default=0, help="seed of the data order, augmentation and rollouts")
    s.add_argument("--workers", type=int, default=1, help="data-loader worker processes (0 = in the main process)")
    s.add_argument("--nproc", type=int, default=1,
                   help="training processes (DistributedDataParallel, gloo on the CPU, nccl on GPUs): each trains on "
                        "its share of every batch of N x the profile's batch size (torchrun starts them itself)")
    s.add_argument("--quiet", action="store_true", help="no progress bars")
    s.set_defaults(func=cmd_train, stage=stage)


def build_parser() -> argparse.ArgumentParser:
    from lbc.agents.registry import AGENT_NAMES
    from lbc.profiles import PROFILES

    parser = argparse.ArgumentParser(prog="lbc", description="Learning by Cheating (CoRL 2019) on an embedded SUMO "
                                     "urban world: train a privileged BEV agent, distil it into a camera agent, "
                                     "benchmark both on CoRL2017 and NoCrash.")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    profiles = ", ".join(PROFILES)

    p = _command(sub, "drive", "drive one episode with an agent (the autopilot or a checkpoint); optional video and "
                               "metrics")
    p.add_argument("--agent", default="autopilot", help=f"agent: {', '.join(AGENT_NAMES)}")
    p.add_argument("--checkpoint", type=Path, default=None,
                   help="model.pt of a learned agent, e.g. checkpoints/cpu/student.pt (camera) or "
                        "checkpoints/cpu/teacher.pt (privileged)")
    _add_set_arg(p, "controller")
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

    c = _command(sub, "collect", "record expert (autopilot) episodes for training: camera, side views, BEV, route, "
                                 "control; resumable")
    c.add_argument("--profile", default="cpu", help=f"run profile: {profiles} (sets camera size and defaults)")
    _add_set_arg(c, "profile")
    c.add_argument("--town", default=None, help="town, or a comma list the episodes take in turn, e.g. "
                                                "town01,gen:1,gen:2 (default: the profile's)")
    c.add_argument("--weathers", default=None, help="weather split (train, all) or comma list (default: train)")
    c.add_argument("--traffic", default=None, help="traffic level (default: the profile's, dense)")
    c.add_argument("--episodes", type=int, default=None, help="episodes to keep (default: the profile's)")
    c.add_argument("--workers", type=int, default=1, help="parallel worker processes (one SUMO each)")
    _add_executor_args(c)
    c.add_argument("--seed", type=int, default=0, help="base seed (episode i uses a seed derived from it and i)")
    c.add_argument("--out", type=Path, required=True, help="dataset folder (rerun the same command to resume)")
    c.add_argument("--quiet", action="store_true", help="no progress bar")
    c.set_defaults(func=cmd_collect)

    t = _command(sub, "train", "train one stage: " + ", ".join(TRAIN_STAGES) + "; resumable (`lbc train STAGE "
                               "--help` for its options)")
    tsub = t.add_subparsers(dest="stage", required=True, metavar="STAGE")
    for stage in TRAIN_STAGES:
        _add_train_stage(tsub, stage)

    k = _command(sub, "benchmark", "run an agent on CoRL2017 or NoCrash; one JSON line per episode; resumable")
    k.add_argument("--agent", default="autopilot", help=f"agent: {', '.join(AGENT_NAMES)}")
    k.add_argument("--checkpoint", type=Path, default=None, help="model.pt of a learned agent")
    _add_set_arg(k, "controller")
    k.add_argument("--label", default=None, help="name in the report (default: LBC, PV, AT or direct by agent)")
    k.add_argument("--suite", default="nocrash", help="corl2017 or nocrash")
    k.add_argument("--tasks", default=None, help="comma list of the suite's tasks (default: all)")
    k.add_argument("--town", default="town02", help="built-in town, generated town (gen:SEED) or a SUMO .net.xml")
    k.add_argument("--keep-net", action="store_true",
                   help="use the net as it is (add no signals, rewrite no signal program that never gives a green)")
    k.add_argument("--weathers", default="test", help="train, test, all, or a comma list of weather names")
    k.add_argument("--seeds", type=int, default=3, help="seeds per route and weather")
    k.add_argument("--routes", type=int, default=None, help="only the first N of the 25 routes of each task")
    k.add_argument("--weather-mode", default="all",
                   help="all: every weather x seed x route; cycle: each (route, seed) drives one weather of the split")
    k.add_argument("--workers", type=int, default=1, help="parallel worker processes (one SUMO each)")
    _add_executor_args(k)
    k.add_argument("--episodes", type=int, default=None, help="run only the first N episodes of the selection")
    k.add_argument("--out", type=Path, required=True, help="results folder (rerun to resume)")
    k.add_argument("--quiet", action="store_true", help="no progress bar")
    k.set_defaults(func=cmd_benchmark)

    q = _command(sub, "reproduce", "the whole chain: expert data, every training, every benchmark, the report; "
                                   "resumable")
    q.add_argument("--profile", default="cpu", help="paper (GPU), cpu (2 CPU cores) or smoke (a minute, for tests)")
    _add_set_arg(q, "profile")
    q.add_argument("--out", type=Path, required=True, help="output folder (rerun the same command to resume)")
    q.add_argument("--quick", action="store_true", help="one seed, test town + test weather only")
    q.add_argument("--workers", type=int, default=2, help="parallel SUMO processes for collection, rollouts and "
                                                          "benchmarks")
    _add_executor_args(q)
    q.add_argument("--quiet", action="store_true", help="no progress output")
    q.set_defaults(func=cmd_reproduce)

    tw = _command(sub, "town", "procedural towns (`lbc town generate --help`); a generated town's name, "
                               "gen:SEED[:SIZE[:STYLE]], drives wherever a town does")
    twsub = tw.add_subparsers(dest="town_command", required=True, metavar="WHAT")
    g = _command(twsub, "generate", "draw an urban town from a seed and write its SUMO net (the same seed and options "
                                    "give the same bytes); prints a JSON summary")
    g.add_argument("--seed", type=int, required=True, help="the town's seed (named splits: train 0-999, "
                                                           "validation 1000-1004, test 2000-2004)")
    g.add_argument("--size", default="medium", help="small (3 x 3 grid lines), medium (4 x 4) or large (5 x 5)")
    g.add_argument("--style", default="carla", help="carla (jittered grid, some curved roads), grid (right angles, "
                                                    "straight roads) or random (more of both)")
    g.add_argument("--out", type=Path, required=True, help="the .net.xml to write")
    g.set_defaults(func=cmd_town)
    r = _command(sub, "report", "tables, charts and maps from benchmark folders")
    r.add_argument("dirs", nargs="+", type=Path, help="benchmark output folders")
    r.add_argument("--out", type=Path, default=Path("report"), help="folder for report.md, CSVs and PNGs")
    r.set_defaults(func=cmd_report)

    b = _command(sub, "speed", "speed measurements, printed as JSON: the world step, training throughput, net "
                               "inference, sensor rendering (`lbc speed WHAT --help` for its options)")
    bsub = b.add_subparsers(dest="speed", required=True, metavar="WHAT")
    w = _command(bsub, "world", "world steps/s for traffic levels x sensor sets, beside the raw libsumo step (JSON)")
    w.add_argument("--town", default="town01", help="town name or .net.xml path")
    w.add_argument("--steps", type=int, default=300, help="timed steps per configuration")
    w.add_argument("--seed", type=int, default=0, help="seed of routes and traffic")
    w.add_argument("--traffic", nargs="+", default=["empty", "regular", "dense"], help="traffic levels")
    w.add_argument("--sensors", nargs="+", default=["none", "bev", "camera", "both"], help="sensor sets")
    w.add_argument("--camera", default="384x160", help="camera resolution WIDTHxHEIGHT")
    w.add_argument("--json", action="store_true", help="print only the JSON list (one line)")
    w.set_defaults(func=cmd_speed)
    tr = _command(bsub, "train", "training samples/s per stage and loader frames/s on a collected dataset (JSON)")
    tr.add_argument("--profile", default="cpu", help="run profile whose nets and inputs are timed")
    tr.add_argument("--data", type=Path, required=True, help="a dataset collected with that profile")
    tr.add_argument("--batches", type=int, default=20, help="timed batches per stage")
    tr.add_argument("--workers", type=int, default=1, help="data-loader worker processes")
    tr.add_argument("--precision", choices=("profile", "fp32", "bf16"), default="profile",
                    help="the training steps' precision: the profile's per stage, or this one for every stage")
    tr.add_argument("--json", action="store_true", help="print the JSON list on one line")
    tr.set_defaults(func=cmd_speed)
    lp = _command(bsub, "loop", "closed-loop steps/s of whole benchmark runs, the autopilot and a learned agent on the "
                                "same episodes (JSON)")
    lp.add_argument("--agent", default="camera", choices=("camera", "privileged", "direct"), help="the learned agent")
    lp.add_argument("--checkpoint", type=Path, required=True, help="its model.pt")
    lp.add_argument("--suite", default="nocrash", help="corl2017 or nocrash")
    lp.add_argument("--town", default="town02", help="town name or .net.xml path")
    lp.add_argument("--tasks", default="regular", help="comma list of the suite's tasks")
    lp.add_argument("--routes", type=int, default=8, help="the first N routes of each task (one seed)")
    lp.add_argument("--workers", type=int, nargs="+", default=[1, 2], help="worker process counts timed")
    lp.add_argument("--json", action="store_true", help="print the JSON list on one line")
    lp.set_defaults(func=cmd_speed)
    inf = _command(bsub, "infer", "milliseconds per image of the learned nets, eager PyTorch against the compiled "
                                  "OpenVINO model, side by side (JSON)")
    inf.add_argument("--profiles", nargs="+", default=["cpu", "paper"], help="profiles whose nets are timed")
    inf.add_argument("--nets", nargs="+", choices=("camera", "privileged"), default=["camera", "privileged"],
                     help="the nets timed")
    inf.add_argument("--batch", type=int, nargs="+", default=[1], help="batch sizes")
    inf.add_argument("--rounds", type=int, default=5, help="alternating rounds per backend (the median is kept)")
    inf.add_argument("--seconds", type=float, default=1.0, help="seconds per round")
    inf.add_argument("--threads", type=int, default=None, help="threads of both backends (default: usable cores)")
    inf.add_argument("--json", action="store_true", help="print the JSON list on one line")
    inf.set_defaults(func=cmd_speed)
    rd = _command(bsub, "render", "milliseconds per frame of the BEV or camera renderer on a town with actors on its "
                                  "lanes and sidewalks (JSON)")
    rd.add_argument("--sensor", required=True, choices=("bev", "camera"), help="the renderer timed")
    rd.add_argument("--town", default="town01", help="town name or .net.xml path")
    rd.add_argument("--vehicles", type=int, default=100, help="vehicles placed on the lanes")
    rd.add_argument("--pedestrians", type=int, default=250, help="pedestrians placed on the sidewalks")
    rd.add_argument("--frames", type=int, default=None, help="timed frames (default: 2000 bev, 300 camera)")
    rd.add_argument("--seed", type=int, default=0, help="seed of the ego poses and actors")
    rd.add_argument("--threads", type=int, nargs="+", default=None,
                    help="OpenCV thread counts, 0 = OpenCV's default (default: 1 for bev, 1 0 for camera; bev takes "
                         "one)")
    rd.add_argument("--weathers", nargs="+", default=None,
                    help="camera only: weathers timed (default: ClearNoon WetNoon HardRainNoon ClearSunset "
                         "SoftRainSunset)")
    rd.add_argument("--camera", default=None, help="camera only: resolution WIDTHxHEIGHT (default: 384x160)")
    rd.add_argument("--json", action="store_true", help="print the JSON on one line")
    rd.set_defaults(func=cmd_speed)
    return parser


EDGE_ID_OPTIONS: tuple[str, ...] = ("--start-edge", "--goal-edge")  # values may begin with "-" (OSM edge ids)


def _join_edge_ids(argv: list[str]) -> list[str]:
    """``--goal-edge -123`` as ``--goal-edge=-123`` (argparse takes a value beginning with "-" for an option)."""
    out, i = [], 0
    while i < len(argv):
        value = argv[i + 1] if i + 1 < len(argv) else ""
        if argv[i] in EDGE_ID_OPTIONS and value.startswith("-") and not value.startswith("--"):
            out.append(f"{argv[i]}={value}")
            i += 2
        else:
            out.append(argv[i])
            i += 1
    return out


def _interrupt(signum, frame) -> None:
    raise KeyboardInterrupt


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(_join_edge_ids(sys.argv[1:] if argv is None else list(argv)))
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
